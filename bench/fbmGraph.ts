// The benchmark texture: 3D Perlin fBm of 8 octaves (lacunarity 2, gain 0.5) over
// position x 8, unfiltered so every octave is evaluated at every pixel, remapped to grey.
import type { GraphDocument } from '../src/graph/types';

/** Frequency of the first octave over the unit slice. */
export const FBM_SCALE = 8;
export const FBM_OCTAVES = 8;

export const fbmGraph: GraphDocument = {
  format: 'texgraph/1',
  name: 'bench: perlin fbm',
  nodes: [
    { id: 'pos', type: 'input/position', position: [0, 0], params: {} },
    { id: 'scale', type: 'math/multiply', position: [150, 0], params: { b: FBM_SCALE } },
    {
      id: 'fbm',
      type: 'fractal/fbm',
      position: [300, 0],
      params: { octaves: FBM_OCTAVES, lacunarity: 2, gain: 0.5, filtered: false },
      settings: { basis: 'perlin3' },
    },
    {
      id: 'grey',
      type: 'math/remap',
      position: [450, 0],
      params: { from_min: -1, from_max: 1, to_min: 0, to_max: 1, clamped: true },
    },
    { id: 'out', type: 'output/surface', position: [600, 0], params: {} },
  ],
  edges: [
    { id: 'e0', from: { node: 'pos', port: 'out' }, to: { node: 'scale', port: 'a' } },
    { id: 'e1', from: { node: 'scale', port: 'out' }, to: { node: 'fbm', port: 'p' } },
    { id: 'e2', from: { node: 'fbm', port: 'out' }, to: { node: 'grey', port: 'x' } },
    { id: 'e3', from: { node: 'grey', port: 'out' }, to: { node: 'out', port: 'color' } },
  ],
  groups: {},
};
