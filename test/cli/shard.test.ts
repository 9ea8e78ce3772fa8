import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { PNG } from 'pngjs';
import { beforeAll, describe, expect, it } from 'vitest';
import { parseShard, shardOf } from '../../src/cli/shard';
import { graph } from '../node/graphs';
import { runCli, tempDir, writeGraph } from './runCli';

describe('shardOf', () => {
  const items = Array.from({ length: 10 }, (_, i) => `g${String(i).padStart(2, '0')}.json`);

  it('cuts the sorted list into N parts differing by at most one, the first ones larger', () => {
    const shuffled = [...items].reverse();
    const parts = [1, 2, 3, 4].map((index) => shardOf(shuffled, { index, total: 4 }, (s) => s));
    expect(parts.map((p) => p.length)).toEqual([3, 3, 2, 2]);
    // in order, disjoint, and together the whole list
    expect(parts.flat()).toEqual(items);
  });

  it('gives empty parts when there are fewer items than parts, and one part is the whole list', () => {
    expect([1, 2, 3].map((index) => shardOf(['b', 'a'], { index, total: 3 }, (s) => s))).toEqual([['a'], ['b'], []]);
    expect(shardOf(items, { index: 1, total: 1 }, (s) => s)).toEqual(items);
  });

  it('sorts by code unit, not by locale, so every machine cuts the same list', () => {
    expect(shardOf(['b.json', 'B.json', 'a.json', 'Z.json'], { index: 1, total: 1 }, (s) => s)).toEqual([
      'B.json',
      'Z.json',
      'a.json',
      'b.json',
    ]);
  });
});

describe('parseShard', () => {
  it('reads K/N', () => {
    expect(parseShard('3/4', 'render')).toEqual({ index: 3, total: 4 });
    expect(parseShard('1/1', 'render')).toEqual({ index: 1, total: 1 });
  });

  it.each([
    ['0/4', /K must be from 1 to 4/],
    ['5/4', /K must be from 1 to 4/],
    ['1/0', /N must be at least 1/],
    ['a/b', /must be K\/N with whole numbers/],
    ['2', /must be K\/N/],
    ['1.5/4', /must be K\/N/],
    ['-1/4', /must be K\/N/],
  ])('refuses "%s" as a usage error', (text, message) => {
    expect(() => parseShard(text, 'render')).toThrow(message);
    try {
      parseShard(text, 'render');
    } catch (e) {
      expect((e as { exitCode: number }).exitCode).toBe(2);
    }
  });
});

describe('texgraph render --shard', { timeout: 120_000 }, () => {
  let dir: string;
  let graphs: string[];
  beforeAll(() => {
    dir = tempDir();
    // five greys, named so that the sorted order differs from the command line's
    graphs = ['e', 'b', 'd', 'a', 'c'].map((name, i) =>
      writeGraph(
        dir,
        `${name}.json`,
        graph(
          [
            ['c', 'input/color', { color: [i / 4, i / 4, i / 4, 1] }],
            ['out', 'output/surface'],
          ],
          ['c.out->out.color'],
        ),
      ),
    );
  });

  it('renders the K-th part of the sorted graphs; the shards together render each graph once', async () => {
    const out = join(dir, 'renders');
    const runs = [];
    for (const k of [1, 2])
      runs.push(await runCli(['render', ...graphs, '-o', out, '--size', '4', '--shard', `${k}/2`]));
    expect(runs.map((r) => r.code)).toEqual([0, 0]);
    expect(runs[0].stdout.trim().split('\n')).toEqual(['a', 'b', 'c'].map((n) => join(out, `${n}.png`)));
    expect(runs[1].stdout.trim().split('\n')).toEqual(['d', 'e'].map((n) => join(out, `${n}.png`)));
    expect(readdirSync(out).sort()).toEqual(['a.png', 'b.png', 'c.png', 'd.png', 'e.png']);
    // each PNG is its own graph's picture: e.json is the first grey (0), a.json the fourth (0.75)
    expect(PNG.sync.read(readFileSync(join(out, 'e.png'))).data[0]).toBe(0);
    expect(PNG.sync.read(readFileSync(join(out, 'a.png'))).data[0]).toBe(191);
  });

  it('makes -o a folder even for one graph, and an empty shard renders nothing and succeeds', async () => {
    const out = join(dir, 'single');
    const one = await runCli(['render', graphs[0], '-o', out, '--size', '4', '--shard', '1/1']);
    expect(one.code, one.stderr).toBe(0);
    expect(readdirSync(out)).toEqual(['e.png']);
    const empty = await runCli(['render', graphs[0], '-o', join(dir, 'empty'), '--size', '4', '--shard', '2/2']);
    expect(empty.code).toBe(0);
    expect(empty.stdout).toBe('');
    expect(empty.stderr).toContain('shard 2/2 has no graphs to render');
  });

  it('is documented in render --help', async () => {
    const help = await runCli(['render', '--help']);
    expect(help.stdout).toMatch(/--shard K\/N\s+render only part K \(from 1\) of N of the graphs, sorted by path/);
  });

  it('refuses a bad K/N with exit 2 and the help to read, before rendering anything', async () => {
    for (const shard of ['0/2', '3/2', 'x/2']) {
      const r = await runCli(['render', ...graphs, '-o', join(dir, 'bad'), '--size', '4', '--shard', shard]);
      expect(r.code, shard).toBe(2);
      expect(r.stderr).toMatch(/--shard/);
      expect(r.stderr).toContain('texgraph render --help');
      expect(r.stdout).toBe('');
    }
    expect(readdirSync(dir)).not.toContain('bad');
  });
});
