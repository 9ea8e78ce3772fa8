// Baking a texture set onto a 100,000-triangle mesh against exporting the same set on the
// plane, 2048x2048, in the same run: the four maps of a set (godot4's base colour, ORM,
// normal, height) through textureSet, PNG compression excluded from both. The bake draws
// every triangle at its UV (a latitude-longitude sphere of 250 x 200 quads, so nearly
// every texel is covered) and adds its MikkTSpace tangents, the coverage pass and the
// padding. Target: the bake <= 2x the export. Each figure is the best of the runs.
import { textureSet, type MapId } from '../src/export/index';
import type { SurfaceMesh } from '../src/mesh/index';
import { prepareBake } from '../src/node/bake';
import { renderMaps } from '../src/node/exportSet';
import { mapSpec } from '../src/export/maps';
import { closeSharedDevice } from '../src/node/sharedDevice';
import { sphereMesh } from '../src/render/shapes/sphereMesh';
import type { Bench, Figure } from './bench';
import { materialDoc as doc } from './materialExport';

const SIZE = 2048;
const RUNS = 2;
const MAPS: readonly MapId[] = ['baseColor', 'orm', 'normalOpenGL', 'height'];

/** The unit sphere with 250 x 200 quads (100,000 triangles), glTF uvs. */
function denseSphere(): SurfaceMesh {
  const data = sphereMesh(250, 200);
  const uvs = data.uvs.slice();
  for (let i = 1; i < uvs.length; i += 2) uvs[i] = 1 - uvs[i];
  return {
    name: 'sphere-100k',
    positions: data.positions,
    normals: data.normals,
    uvs,
    tangents: null,
    indices: data.indices!,
    bounds: { min: [-1, -1, -1], max: [1, 1, 1] },
  };
}

const bench: Bench = {
  name: 'bake',
  async run(): Promise<Figure[]> {
    const mesh = denseSphere();
    const exports: number[] = [];
    const bakes: number[] = [];
    const prepares: number[] = [];
    const noPng = () => new Uint8Array(0);
    // Warm-up: programs linked once, as a second export or bake of the same graph finds them.
    await renderMaps(doc, MAPS.map(mapSpec), 64);
    const warm = prepareBake(doc, { mesh }, { size: 64, name: 'bench' });
    await textureSet(doc, { preset: 'godot4', size: 64, name: 'bench', maps: MAPS }, warm.renderer);
    warm.renderer.dispose();
    for (let run = 0; run < RUNS; run++) {
      let start = performance.now();
      await textureSet(
        doc,
        { preset: 'godot4', size: SIZE, name: 'bench', maps: MAPS },
        { renderMaps: (maps, size) => renderMaps(doc, maps, size), encodePng: noPng },
      );
      exports.push(performance.now() - start);
      start = performance.now();
      const { renderer } = prepareBake(doc, { mesh }, { size: SIZE, name: 'bench' });
      prepares.push(performance.now() - start);
      await textureSet(
        doc,
        { preset: 'godot4', size: SIZE, name: 'bench', maps: MAPS },
        { renderMaps: renderer.renderMaps, encodePng: noPng },
      );
      renderer.dispose();
      bakes.push(performance.now() - start);
    }
    closeSharedDevice();
    const e = Math.min(...exports);
    const b = Math.min(...bakes);
    const p = Math.min(...prepares);
    return [
      { label: `set export on the plane ${SIZE}x${SIZE} (4 maps)`, value: e, unit: 'ms' },
      { label: `set baked onto 100,000 triangles ${SIZE}x${SIZE}`, value: b, unit: 'ms' },
      {
        label: '  of which MikkTSpace tangents and UV checks',
        value: p,
        unit: 'ms',
        note: 'none for a mesh with tangents',
      },
      { label: 'bake / export', value: b / e, unit: 'x', note: 'target <= 2' },
      { label: 'bake / export, the mesh with tangents', value: (b - p) / e, unit: 'x' },
    ];
  },
};
export default bench;
