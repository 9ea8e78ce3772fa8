import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { PNG } from 'pngjs';
import { afterAll, describe, expect, it } from 'vitest';
import { closeSharedDevice } from '../../src/node/sharedDevice';
import { glbFile, gltfDocument, gltfFiles } from '../mesh/meshFiles';
import { torusKnot } from '../mesh/models';
import { graph } from '../node/graphs';
import { runCli, tempDir, writeGraph } from './runCli';

afterAll(() => closeSharedDevice());

const noise = graph(
  [
    ['pos', 'input/position'],
    ['noise', 'noise/perlin3'],
    ['out', 'output/surface'],
  ],
  ['pos.out->noise.p', 'noise.out->out.color'],
);

describe('texgraph render --mesh', () => {
  it('renders the graph on a GLB, .gltf or OBJ mesh into a PNG of the requested size, over the background', async () => {
    const dir = tempDir();
    const good = writeGraph(dir, 'noise.json', noise);
    const doc = gltfDocument([{ primitives: [torusKnot({ tubular: 96, radial: 10 })] }]);
    writeFileSync(join(dir, 'knot.glb'), (await glbFile('knot.glb', doc)).bytes);
    for (const f of await gltfFiles('knot.gltf', doc)) writeFileSync(join(dir, f.name), f.bytes);
    writeFileSync(join(dir, 'tri.obj'), 'v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n');
    for (const model of ['knot.glb', 'knot.gltf', 'tri.obj']) {
      const out = join(dir, `${model}.png`);
      const run = await runCli([
        'render',
        good,
        '--mesh',
        join(dir, model),
        '-o',
        out,
        '--size',
        '40x32',
        '--background',
        '0000ff',
      ]);
      expect(run.stderr).toBe('');
      expect(run.code).toBe(0);
      const png = PNG.sync.read(readFileSync(out));
      expect([png.width, png.height]).toEqual([40, 32]);
      expect(Array.from(png.data.subarray(0, 4))).toEqual([0, 0, 255, 255]);
      const centre = (16 * 40 + 20) * 4;
      expect(png.data[centre + 2]).not.toBe(255);
    }
  });

  it('reports a broken or missing mesh with its name (exit 1) and writes nothing', async () => {
    const dir = tempDir();
    const good = writeGraph(dir, 'noise.json', noise);
    const out = join(dir, 'x.png');
    const missing = await runCli(['render', good, '--mesh', join(dir, 'absent.glb'), '-o', out]);
    expect(missing.code).toBe(1);
    expect(missing.stderr).toBe(`${join(dir, 'absent.glb')}: cannot read the mesh: no such file\n`);
    const [gltf] = await gltfFiles(
      'lonely.gltf',
      gltfDocument([{ primitives: [torusKnot({ tubular: 8, radial: 4 })] }]),
    );
    writeFileSync(join(dir, 'lonely.gltf'), gltf.bytes);
    const noBin = await runCli(['render', good, '--mesh', join(dir, 'lonely.gltf'), '-o', out]);
    expect(noBin.code).toBe(1);
    expect(noBin.stderr).toBe(`${join(dir, 'lonely.gltf')}: cannot read its buffer "lonely.bin": no such file\n`);
    writeFileSync(join(dir, 'bad.obj'), 'v 0 0 0\nf 1 2 3\n');
    const bad = await runCli(['render', good, '--mesh', join(dir, 'bad.obj'), '-o', out]);
    expect(bad.code).toBe(1);
    expect(bad.stderr).toBe(
      `${join(dir, 'bad.obj')}, line 2: the face corner "2" names vertex 2, but 1 vertices are defined before it\n`,
    );
    expect(existsSync(out)).toBe(false);
  });

  it('prints what was left out of the mesh as warnings and still renders', async () => {
    const dir = tempDir();
    const good = writeGraph(dir, 'noise.json', noise);
    writeFileSync(join(dir, 'lines.obj'), 'v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\nl 1 2\n');
    const run = await runCli([
      'render',
      good,
      '--mesh',
      join(dir, 'lines.obj'),
      '-o',
      join(dir, 'l.png'),
      '--size',
      '8',
    ]);
    expect(run.code).toBe(0);
    expect(run.stderr).toBe(`${join(dir, 'lines.obj')}: left out 1 "l" line (texgraph reads faces only)\n`);
  });

  it('refuses --mesh with --shape or --tileable (exit 2)', async () => {
    const dir = tempDir();
    const good = writeGraph(dir, 'noise.json', noise);
    const both = await runCli(['render', good, '--mesh', 'a.glb', '--shape', 'cube', '-o', join(dir, 'x.png')]);
    expect(both.code).toBe(2);
    expect(both.stderr).toContain('give --mesh or --shape, not both');
    const tile = await runCli(['render', good, '--mesh', 'a.glb', '--tileable', '-o', join(dir, 'x.png')]);
    expect(tile.code).toBe(2);
    expect(tile.stderr).toContain('a mesh cannot repeat');
  });
});
