// Texture-set export against one colour render of the same material graph, at 1024x1024 and
// 2048x2048, in the same run: the four maps of a set (godot4's base colour, ORM, normal,
// height), built as `texgraph export` builds them (textureSet over renderSetMaps: one draw
// per tile writes every map's values to RGBA8 and RGBA32F attachments, the slice's normals
// from the height's differences between neighbouring texels), against render() of the colour
// (PNG compression excluded from both). Target: the set <= 3x the colour render. For
// comparison, the former way: each map its own program and float pass (mapMain), the
// normal's evaluating the height 5 times, encoded on the CPU. Each figure is the best of the runs.
import { textureSet, type MapId } from '../src/export/index';
import { renderMap, renderMaps } from '../src/node/exportSet';
import { encodeMap, HEIGHT_IN_NORMAL, mapSpec } from '../src/export/maps';
import { render } from '../src/node/render';
import { closeSharedDevice } from '../src/node/sharedDevice';
import type { GraphDocument } from '../src/graph/types';
import type { Bench, Figure } from './bench';

const SIZES = [1024, 2048];
const RUNS = 3;
const MAPS: readonly MapId[] = ['baseColor', 'orm', 'normalOpenGL', 'height'];

/** Perlin noise scaled 8x into a ramp (colour), the same noise as height and roughness (the bake bench's too). */
export const materialDoc: GraphDocument = {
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
const doc = materialDoc;

/** The former export: each map rendered alone as floats and encoded, the height from the normal's pass. */
function perMapPasses(size: number): void {
  for (const id of MAPS) {
    if (id === 'height') continue;
    const floats = renderMap(doc, id, size);
    encodeMap(mapSpec(id), floats, size, size);
    if (mapSpec(id).normal) encodeMap(mapSpec('height'), floats, size, size, HEIGHT_IN_NORMAL);
  }
}

const bench: Bench = {
  name: 'material export',
  async run(): Promise<Figure[]> {
    // Warm-up: programs linked once, as a second export of the same graph finds them.
    await render(doc, { width: 64, height: 64 });
    await renderMaps(doc, MAPS.map(mapSpec), 64);
    perMapPasses(64);
    const figures: Figure[] = [];
    for (const size of SIZES) {
      const colour: number[] = [];
      const set: number[] = [];
      const former: number[] = [];
      for (let run = 0; run < RUNS; run++) {
        let start = performance.now();
        await render(doc, { width: size, height: size });
        colour.push(performance.now() - start);
        start = performance.now();
        await textureSet(
          doc,
          { preset: 'godot4', size, name: 'bench', maps: MAPS },
          { renderMaps: (maps, n) => renderMaps(doc, maps, n), encodePng: () => new Uint8Array(0) },
        );
        set.push(performance.now() - start);
        start = performance.now();
        perMapPasses(size);
        former.push(performance.now() - start);
      }
      const c = Math.min(...colour);
      const s = Math.min(...set);
      const f = Math.min(...former);
      figures.push(
        { label: `colour render ${size}x${size}`, value: c, unit: 'ms' },
        { label: `set export ${size}x${size} (4 maps)`, value: s, unit: 'ms' },
        { label: `set / colour ${size}`, value: s / c, unit: 'x', note: 'target <= 3' },
        {
          label: `per-map passes ${size} / colour`,
          value: f / c,
          unit: 'x',
          note: 'the former export, for comparison',
        },
      );
    }
    closeSharedDevice();
    return figures;
  },
};
export default bench;
