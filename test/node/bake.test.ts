/**
 * Bakes on Mesa: every texel of the atlas holds the material at the surface point its UVs map
 * it to (a UV sphere, the cube's and cylinder's bake atlases, a sphere of 90 UV islands),
 * the padding fills the texels around every island from the island, and every baked GLB
 * passes the Khronos glTF validator with 0 errors and 0 warnings.
 */
import { afterAll, describe, expect, it } from 'vitest';
// @ts-expect-error gltf-validator ships no type declarations
import { validateBytes } from 'gltf-validator';
import { shapeSurface } from '../../src/bake/bakeShapes';
import { bake, bakeMap, type BakeTarget } from '../../src/node/bake';
import { MAX_MESH_TRIANGLES } from '../../src/mesh/index';
import { TexgraphError } from '../../src/node/TexgraphError';
import { sampleGraph } from '../../src/node/sample';
import { closeSharedDevice } from '../../src/node/sharedDevice';
import type { SurfaceMesh } from '../../src/mesh/index';
import { interpolate, islandSphere, surfaceLocator } from '../bake/bakeMeshes';
import { generateTangents } from 'mikktspace';
import { bakeMesh } from '../../src/bake/bakeMesh';
import { graph } from './graphs';

afterAll(() => closeSharedDevice());

/** Base colour: a low-frequency noise of the position (little to filter across a texel), bumped by it. */
const smooth = graph(
  [
    ['pos', 'input/position'],
    ['scale', 'coord/scale', { uniform_factor: 1.5 }],
    ['noise', 'noise/perlin3'],
    ['out', 'output/surface'],
  ],
  ['pos.out->scale.p', 'scale.out->noise.p', 'noise.out->out.color', 'noise.out->out.height'],
);

const SIZE = 128;

const targets: [string, BakeTarget, SurfaceMesh][] = [
  ['a UV sphere', { shape: 'sphere' }, shapeSurface('sphere')],
  ['the cube', { shape: 'cube' }, shapeSurface('cube')],
  ['the cylinder', { shape: 'cylinder' }, shapeSurface('cylinder')],
  // islandSphere's bounding box is [-1, 1]^3, so its texture space is its object space.
  ['a sphere of one UV island per triangle', { mesh: islandSphere() }, islandSphere()],
];

describe('bake', () => {
  it.each(targets)(
    'the base colour baked onto %s equals the material at each texel’s surface point',
    async (_name, target, mesh) => {
      const floats = bakeMap(smooth, target, 'baseColor', { size: SIZE });
      const texels: number[] = [];
      const points: [number, number, number][] = [];
      const surfacePoint = surfaceLocator(mesh);
      // Every 7th texel whose centre lies well inside a triangle (not on an edge two triangles share).
      for (let i = 0; i < SIZE * SIZE; i += 7) {
        const [x, y] = [i % SIZE, Math.floor(i / SIZE)];
        const hit = surfacePoint((x + 0.5) / SIZE, (y + 0.5) / SIZE);
        if (!hit || hit.inset < 0.01) continue;
        texels.push(i);
        points.push(hit.point);
      }
      expect(texels.length).toBeGreaterThan(200);
      // The graph's output is the noise, a float: grey.
      const expected = (await sampleGraph(smooth, points)) as number[];
      let worst = 0;
      texels.forEach((t, k) => {
        for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(floats[t * 4 + c] - expected[k]));
      });
      expect(worst).toBeLessThan(0.01);
    },
  );

  it.each(targets)(
    'the normal baked onto %s, read in its tangent space as engines read it, is the analytic bump normal within 1 degree',
    (_name, target, surface) => {
      // h = A sin(3x) cos(2y) + C z, bumped with strength S: n' = normalize(n - S (g - (g.n) n)).
      const [A, C, S] = [0.3, 0.2, 0.5];
      const doc = graph(
        [
          ['pos', 'input/position'],
          [
            'h',
            'code',
            {},
            { code: `float f(vec3 p) { return ${A} * sin(3.0 * p.x) * cos(2.0 * p.y) + ${C} * p.z; }` },
          ],
          ['out', 'output/surface', { bump_strength: S }],
        ],
        ['pos.out->h.p', 'h.out->out.height'],
      );
      const floats = bakeMap(doc, target, 'normalOpenGL', { size: SIZE });
      // The mesh as the bake drew it: its MikkTSpace tangents (the GLB stores the same).
      const mesh = bakeMesh(surface, generateTangents);
      const locate = surfaceLocator(mesh);
      const unit = (v: number[]) => v.map((c) => c / Math.hypot(...v));
      const dot = (a: number[], b: number[]) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
      const cross = (a: number[], b: number[]) => [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
      ];
      let worst = 0;
      let count = 0;
      for (let i = 0; i < SIZE * SIZE; i += 5) {
        const hit = locate(((i % SIZE) + 0.5) / SIZE, (Math.floor(i / SIZE) + 0.5) / SIZE);
        if (!hit || hit.inset < 0.01) continue;
        const [x, y] = hit.point;
        const n = unit(interpolate(mesh.normals, 3, hit));
        const g = [3 * A * Math.cos(3 * x) * Math.cos(2 * y), -2 * A * Math.sin(3 * x) * Math.sin(2 * y), C];
        const gn = dot(g, n);
        const expected = unit(n.map((c, k) => c - S * (g[k] - gn * c)));
        // An engine's decoding (glTF): t orthogonalised against n, b = w n x t.
        const tangent = interpolate(mesh.tangents, 4, hit);
        const t = unit(tangent.slice(0, 3).map((c, k) => c - n[k] * dot(tangent, n)));
        const b = cross(n, t).map((c) => c * Math.sign(tangent[3]));
        const [tx, ty, tz] = [floats[i * 4], floats[i * 4 + 1], floats[i * 4 + 2]];
        const drawn = unit([0, 1, 2].map((k) => tx * t[k] + ty * b[k] + tz * n[k]));
        worst = Math.max(worst, (Math.acos(Math.min(1, dot(drawn, expected))) * 180) / Math.PI);
        count++;
      }
      expect(count).toBeGreaterThan(300);
      expect(worst).toBeLessThan(1);
    },
  );

  it('pads the texels around every UV island with the island’s own values', () => {
    const mesh = islandSphere();
    const floats = bakeMap(smooth, { mesh }, 'baseColor', { size: SIZE, padding: 4 });
    // Texels near a triangle's edge (half a texel or so) may or may not be rasterised: their
    // values count as the island's, and the texels clearly outside every triangle are checked.
    const near = surfaceLocator(mesh, 0.05);
    const island = new Set<number>();
    for (let i = 0; i < SIZE * SIZE; i++)
      if (near(((i % SIZE) + 0.5) / SIZE, (Math.floor(i / SIZE) + 0.5) / SIZE)) island.add(i);
    const values = new Set([...island].map((i) => floats.slice(i * 4, i * 4 + 4).join()));
    let padded = 0;
    for (let i = 0; i < SIZE * SIZE; i++) {
      if (island.has(i)) continue;
      const [x, y] = [i % SIZE, Math.floor(i / SIZE)];
      // Within one texel (8 neighbours) of an island, so at most 3 from a drawn texel: padding 4 reached it.
      const nextToIsland = [-1, 0, 1].some((dy) =>
        [-1, 0, 1].some((dx) => x + dx >= 0 && x + dx < SIZE && island.has((y + dy) * SIZE + x + dx)),
      );
      if (!nextToIsland) continue;
      padded++;
      expect(values.has(floats.slice(i * 4, i * 4 + 4).join())).toBe(true);
      expect(floats[i * 4 + 3]).toBe(1);
    }
    expect(padded).toBeGreaterThan(500);
  });

  it('refuses a mesh of more triangles than MAX_MESH_TRIANGLES in words, before drawing anything', async () => {
    const mesh: SurfaceMesh = {
      ...islandSphere(),
      name: 'huge.glb',
      indices: new Uint32Array((MAX_MESH_TRIANGLES + 1) * 3),
    };
    const baking = bake(smooth, { mesh }, { size: 16, name: 'huge' });
    await expect(baking).rejects.toThrow(TexgraphError);
    await expect(baking).rejects.toThrow(/huge\.glb has 3,000,001 triangles; a bake takes at most 3,000,000/);
  });

  it.each(targets)('the GLB baked onto %s validates with 0 errors and 0 warnings', async (_name, target) => {
    const { files, warnings } = await bake(smooth, target, { size: 64, name: 'baked' });
    expect(warnings).toEqual([]);
    expect(files.map((f) => f.file)).toEqual(['baked.glb']);
    const report = await validateBytes(new Uint8Array(files[0].bytes), { writeTimestamp: false });
    expect(report.issues.messages.filter((m: { severity: number }) => m.severity <= 1)).toEqual([]);
    expect(report.issues.numErrors).toBe(0);
    expect(report.issues.numWarnings).toBe(0);
    const images = report.info.resources.filter((r: { mimeType?: string }) => r.mimeType === 'image/png');
    expect(images.length).toBe(3);
  });
});
