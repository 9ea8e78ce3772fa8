/** texgraph export: a texture set on disk from a graph file, and its usage errors. */
import { existsSync, mkdtempSync, readdirSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { closeSharedDevice } from '../../src/node/sharedDevice';
import { graph } from '../node/graphs';
import { runCli } from './runCli';

afterAll(() => closeSharedDevice());

const dir = mkdtempSync(join(tmpdir(), 'texgraph-export-'));
const file = join(dir, 'brass.texgraph.json');
writeFileSync(
  file,
  JSON.stringify(
    graph(
      [
        ['c', 'input/color', { color: [0.8, 0.6, 0.2, 1] }],
        ['out', 'output/surface', { metallic: 1, roughness: 0.3 }],
      ],
      ['c.out->out.color'],
    ),
  ),
);

describe('texgraph export', () => {
  it("writes the preset's files named after the graph file and lists them on stdout", async () => {
    const out = join(dir, 'set');
    const run = await runCli(['export', file, '-o', out, '--preset', 'godot4', '--size', '8']);
    expect(run.stderr).toBe('');
    expect(run.code).toBe(0);
    expect(readdirSync(out).sort()).toEqual([
      'brass.mtlx',
      'brass_albedo.png',
      'brass_emission.png',
      'brass_height.png',
      'brass_normal.png',
      'brass_orm.png',
    ]);
    expect(run.stdout.trim().split('\n')).toHaveLength(6);
  });

  it('refuses an unknown preset and a non-square size with exit 2, writing nothing', async () => {
    const out = join(dir, 'none');
    const bad = await runCli(['export', file, '-o', out, '--preset', 'quake']);
    expect(bad.code).toBe(2);
    expect(bad.stderr).toMatch(/preset/);
    const wide = await runCli(['export', file, '-o', out, '--size', '16x8']);
    expect(wide.code).toBe(2);
    expect(wide.stderr).toMatch(/square/);
    expect(existsSync(out)).toBe(false);
  });
});
