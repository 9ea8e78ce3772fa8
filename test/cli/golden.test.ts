import { readdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { PNG } from 'pngjs';
import { beforeAll, describe, expect, it } from 'vitest';
import { encodePng } from '../../src/node/PngWriter';
import { graph, uvGraph } from '../node/graphs';
import { runCli, tempDir, writeGraph } from './runCli';

let dir: string;
let results: string;
beforeAll(() => {
  dir = tempDir();
  results = join(dir, 'results');
  writeGraph(dir, 'uv.json', uvGraph);
  writeGraph(
    dir,
    'time.json',
    graph(
      [
        ['t', 'input/time'],
        ['out', 'output/surface'],
      ],
      ['t.out->out.color'],
    ),
  );
});

const golden = (name: string) => join(dir, `${name}.mesa-llvmpipe.png`);

describe('texgraph golden', () => {
  it('fails on missing goldens, creates them with --update, then passes', async () => {
    const first = await runCli(['golden', dir, '--results', results]);
    expect(first.code).toBe(1);
    expect(first.stderr).toContain('missing');
    expect(readdirSync(results)).toContain('uv.actual.png');
    const update = await runCli(['golden', dir, '--results', results, '--update']);
    expect(update.code).toBe(0);
    expect(update.stdout).toContain('4 created');
    const manifest = JSON.parse(readFileSync(join(dir, 'manifest.json'), 'utf8'));
    expect(manifest.renderers['mesa-llvmpipe'].renderer).toMatch(/llvmpipe/);
    const again = await runCli(['golden', dir, '--results', results]);
    expect(again.code).toBe(0);
    expect(again.stdout).toContain('4 cases: 4 passed');
  });

  it('tolerates 2/255 and 0.1% of pixels, fails beyond, writes diff images, and updates only failures', async () => {
    const uv = PNG.sync.read(readFileSync(golden('uv')));
    const n = uv.width * uv.height;
    // Every pixel off by 2 in red, and 0.1% of pixels off by a lot: still a pass.
    const tolerable = Uint8Array.from(uv.data);
    for (let p = 0; p < n; p++) tolerable[p * 4] = Math.min(255, tolerable[p * 4] + 2);
    for (let p = 0; p < Math.floor(n * 0.001); p++) tolerable[p * 4 + 1] ^= 0x80;
    writeFileSync(golden('uv'), encodePng(uv.width, uv.height, tolerable));
    expect((await runCli(['golden', dir, '--results', results])).code).toBe(0);
    // One more failing pixel tips it over.
    const failing = Uint8Array.from(tolerable);
    failing[(n - 1) * 4 + 2] ^= 0x80;
    writeFileSync(golden('uv'), encodePng(uv.width, uv.height, failing));
    const untouched = statSync(golden('time')).mtimeMs;
    const run = await runCli(['golden', dir, '--results', results]);
    expect(run.code).toBe(1);
    expect(run.stderr).toMatch(/uv \(.*uv\.json\): 17 of 16384 pixels differ/);
    for (const kind of ['actual', 'expected', 'diff']) expect(readdirSync(results)).toContain(`uv.${kind}.png`);
    const diff = PNG.sync.read(readFileSync(join(results, 'uv.diff.png')));
    expect(Array.from(diff.data.subarray((n - 1) * 4, n * 4))).toEqual([255, 0, 0, 255]);
    const update = await runCli(['golden', dir, '--results', results, '--update']);
    expect(update.code).toBe(0);
    expect(update.stdout).toContain('1 updated');
    expect(statSync(golden('time')).mtimeMs).toBe(untouched);
    expect((await runCli(['golden', dir, '--results', results])).code).toBe(0);
  });

  it('reports a case that does not render as an error, which --update cannot fix', async () => {
    const bad = tempDir();
    writeGraph(
      bad,
      'bad.json',
      graph(
        [
          ['x', 'noise/not_a_node'],
          ['out', 'output/surface'],
        ],
        ['x.out->out.color'],
      ),
    );
    const run = await runCli(['golden', bad, '--update']);
    expect(run.code).toBe(1);
    expect(run.stderr).toContain('bad.json');
    expect(run.stderr).toContain('not_a_node');
  });
});
