/**
 * texgraph bake: a GLB mesh (a torus knot with a UV seam) or a built-in shape baked into one
 * GLB that passes the Khronos validator, a preset's maps into a folder, and bad input (a mesh
 * without UVs, a missing file, a wrong output) refused in words with the input's exit code.
 */
import { existsSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
// @ts-expect-error gltf-validator ships no type declarations
import { validateBytes } from 'gltf-validator';
import { closeSharedDevice } from '../../src/node/sharedDevice';
import { glbFile, gltfDocument } from '../mesh/meshFiles';
import { torusKnot } from '../mesh/models';
import { graph } from '../node/graphs';
import { runCli, tempDir, writeGraph } from './runCli';

afterAll(() => closeSharedDevice());

const bumpy = graph(
  [
    ['pos', 'input/position'],
    ['scale', 'coord/scale', { uniform_factor: 3 }],
    ['noise', 'noise/perlin3'],
    ['ramp', 'color/ramp'],
    ['out', 'output/surface', { metallic: 0.3 }],
  ],
  ['pos.out->scale.p', 'scale.out->noise.p', 'noise.out->ramp.t', 'ramp.out->out.color', 'noise.out->out.height'],
);

async function validate(file: string) {
  const report = await validateBytes(new Uint8Array(readFileSync(file)), { writeTimestamp: false });
  return report as { issues: { numErrors: number; numWarnings: number }; info: { totalTriangleCount: number } };
}

describe('texgraph bake', () => {
  it('bakes a GLB mesh into one GLB with its triangles and maps that validates with 0 errors and 0 warnings', async () => {
    const dir = tempDir();
    const file = writeGraph(dir, 'bumpy.json', bumpy);
    const knot = gltfDocument([{ primitives: [torusKnot({ tubular: 96, radial: 10 })] }]);
    writeFileSync(join(dir, 'knot.glb'), (await glbFile('knot.glb', knot)).bytes);
    const out = join(dir, 'baked', 'knot.glb');
    const run = await runCli(['bake', file, '--mesh', join(dir, 'knot.glb'), '-o', out, '--size', '64']);
    expect(run.stderr).toBe('');
    expect(run.code).toBe(0);
    expect(run.stdout.trim()).toBe(out);
    const report = await validate(out);
    expect(report.issues.numErrors).toBe(0);
    expect(report.issues.numWarnings).toBe(0);
    expect(report.info.totalTriangleCount).toBe(96 * 10 * 2);
  });

  it('bakes a built-in cube in one command, and a preset’s maps into a folder', async () => {
    const dir = tempDir();
    const file = writeGraph(dir, 'bumpy.json', bumpy);
    const glb = join(dir, 'cube.glb');
    const run = await runCli(['bake', file, '--shape', 'cube', '-o', glb, '--size', '32']);
    expect(run.code).toBe(0);
    expect((await validate(glb)).issues.numErrors).toBe(0);
    const maps = join(dir, 'maps');
    const preset = await runCli(['bake', file, '--shape', 'sphere', '-o', maps, '--size', '32', '--preset', 'unreal']);
    expect(preset.code).toBe(0);
    expect(readdirSync(maps).sort()).toEqual([
      'T_Bumpy_BC.png',
      'T_Bumpy_E.png',
      'T_Bumpy_H.png',
      'T_Bumpy_N.png',
      'T_Bumpy_ORM.png',
      'bumpy.mtlx',
    ]);
  });

  it('refuses a mesh without UVs in words that offer the built-in shapes, and writes nothing', async () => {
    const dir = tempDir();
    const file = writeGraph(dir, 'bumpy.json', bumpy);
    writeFileSync(join(dir, 'tri.obj'), 'v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n');
    const out = join(dir, 'tri.glb');
    const run = await runCli(['bake', file, '--mesh', join(dir, 'tri.obj'), '-o', out, '--size', '32']);
    expect(run.code).toBe(1);
    expect(run.stderr).toMatch(/tri\.obj has no UVs .*bake onto a built-in shape \(sphere, cube or cylinder\)/);
    expect(existsSync(out)).toBe(false);
  });

  it('refuses a missing mesh file and an output that is not a .glb without --preset', async () => {
    const dir = tempDir();
    const file = writeGraph(dir, 'bumpy.json', bumpy);
    const missing = await runCli(['bake', file, '--mesh', join(dir, 'nope.glb'), '-o', join(dir, 'o.glb')]);
    expect(missing.code).toBe(1);
    expect(missing.stderr).toMatch(/nope\.glb/);
    const folder = await runCli(['bake', file, '--shape', 'sphere', '-o', join(dir, 'out')]);
    expect(folder.code).toBe(2);
    expect(folder.stderr).toMatch(/without --preset, -o names the \.glb to write/);
  });
});
