// Texture-set export against one colour render of the same material graph, 2048x2048, in
// the same run: the four maps of a set (godot4's base colour, ORM, normal, height), built as
// `texgraph export` builds them (textureSet: each map's pass rendered as floats through the
// Mesa device and packed into its samples; the height from the normal's pass), against
// render() of the colour (PNG compression excluded from both). Target: the set <= 3x the
// colour render. The normal's pass evaluates the height 5 times on the plane (the centre
// and central differences along x and y), so graphs whose height is most of their cost pay
// most. Each figure is the best of the runs.
import { textureSet, type MapId } from '../src/export/index';
import { renderMap, renderMaps } from '../src/node/exportSet';
import { render } from '../src/node/render';
import { closeSharedDevice } from '../src/node/sharedDevice';
import type { GraphDocument } from '../src/graph/types';
import type { Bench, Figure } from './bench';

const SIZE = 2048;
const RUNS = 3;
const MAPS: readonly MapId[] = ['baseColor', 'orm', 'normalOpenGL', 'height'];

/** Perlin noise scaled 8x into a ramp (colour), the same noise as height and roughness. */
const doc: GraphDocument = {
  format: 'texgraph/1',
  nodes: [
    { id: 'pos', type: 'input/position', position: [0, 0], params: {} },
    { id: 'scale', type: 'coord/scale', position: [200, 0], params: { uniform_factor: 8 } },
    { id: 'noise', type: 'noise/perlin3', position: [400, 0], params: {} },
    { id: 'ramp', type: 'color/ramp', position: [600, 0], params: {} },
    { id: 'out', type: 'output/surface', position: [800, 0], params: { metallic: 0.2 } },
  ],
  edges: [
    { id: 'e1', from: { node: 'pos', port: 'out' }, to: { node: 'scale', port: 'p' } },
    { id: 'e2', from: { node: 'scale', port: 'out' }, to: { node: 'noise', port: 'p' } },
    { id: 'e3', from: { node: 'noise', port: 'out' }, to: { node: 'ramp', port: 't' } },
    { id: 'e4', from: { node: 'ramp', port: 'out' }, to: { node: 'out', port: 'color' } },
    { id: 'e5', from: { node: 'noise', port: 'out' }, to: { node: 'out', port: 'height' } },
    { id: 'e6', from: { node: 'noise', port: 'out' }, to: { node: 'out', port: 'roughness' } },
  ],
  groups: {},
};

const bench: Bench = {
  name: 'material export',
  async run(): Promise<Figure[]> {
    const colour: number[] = [];
    const set: number[] = [];
    // Warm-up: programs linked once, as a second export of the same graph finds them.
    await render(doc, { width: 64, height: 64 });
    for (const id of MAPS) renderMap(doc, id, 64);
    for (let run = 0; run < RUNS; run++) {
      let start = performance.now();
      await render(doc, { width: SIZE, height: SIZE });
      colour.push(performance.now() - start);
      start = performance.now();
      await textureSet(
        doc,
        { preset: 'godot4', size: SIZE, name: 'bench', maps: MAPS },
        { renderMaps: (maps, size) => renderMaps(doc, maps, size), encodePng: () => new Uint8Array(0) },
      );
      set.push(performance.now() - start);
    }
    closeSharedDevice();
    const c = Math.min(...colour);
    const s = Math.min(...set);
    return [
      { label: `colour render ${SIZE}x${SIZE}`, value: c, unit: 'ms' },
      { label: `set export ${SIZE}x${SIZE} (4 maps)`, value: s, unit: 'ms' },
      { label: 'set / colour', value: s / c, unit: 'x', note: 'target <= 3' },
    ];
  },
};
export default bench;
