import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { PNG } from 'pngjs';
import { beforeAll, describe, expect, it } from 'vitest';
import { graph, uvGraph } from '../node/graphs';
import { spawnCli, tempDir, writeGraph } from './runCli';

let dir: string;
let good: string;
let broken: string;
beforeAll(() => {
  dir = tempDir();
  good = writeGraph(dir, 'uv.json', uvGraph);
  const bad = graph(
    [
      ['uv', 'input/uv'],
      ['out', 'output/surface'],
    ],
    ['uv.nope->out.color'],
  );
  broken = writeGraph(dir, 'broken.json', bad);
});

function glslangOk(source: string, stage = 'frag'): boolean {
  try {
    execFileSync('glslangValidator', ['--stdin', '-S', stage], { input: source });
    return true;
  } catch {
    return false;
  }
}

const noStack = (text: string) => expect(text).not.toMatch(/\n\s+at .*:\d+:\d+/);

// Each spawn starts Node and tsx: allow for a loaded machine.
describe('texgraph (spawned)', { timeout: 120_000 }, () => {
  it('prints help with the exit codes, and usage errors exit 2', () => {
    const help = spawnCli(['--help']);
    expect(help.code).toBe(0);
    for (const c of ['validate', 'compile', 'render', 'sample', 'golden']) expect(help.stdout).toContain(c);
    expect(help.stdout).toMatch(/Exit codes:[\s\S]*2\s+usage/);
    const none = spawnCli([]);
    expect(none.code).toBe(2);
    expect(none.stderr).toContain('Usage: texgraph COMMAND');
    const unknown = spawnCli(['paint']);
    expect(unknown.code).toBe(2);
    expect(unknown.stderr).toContain('unknown command "paint"');
  });

  it.each(['validate', 'compile', 'render', 'export', 'bake', 'sample', 'golden'])(
    '%s --help documents usage and exit codes',
    (name) => {
      const run = spawnCli([name, '--help']);
      expect(run.code).toBe(0);
      expect(run.stdout).toContain(`Usage: texgraph ${name}`);
      expect(run.stdout).toContain('Exit codes');
      expect(run.stderr).toBe('');
    },
  );

  it('rejects an unknown option with exit 2 and the command to read', () => {
    const run = spawnCli(['render', good, '--colour', 'red']);
    expect(run.code).toBe(2);
    expect(run.stderr).toContain("Unknown option '--colour'");
    expect(run.stderr).toContain('texgraph render --help');
    noStack(run.stderr);
  });

  it('compiles to GLSL that glslangValidator accepts, and to Shadertoy code', () => {
    const run = spawnCli(['compile', good]);
    expect(run.code).toBe(0);
    expect(run.stdout.startsWith('#version 300 es\n')).toBe(true);
    expect(glslangOk(run.stdout)).toBe(true);
    const toy = spawnCli(['compile', good, '--format', 'shadertoy']);
    expect(toy.code).toBe(0);
    expect(toy.stdout).toContain('void mainImage(out vec4 fragColor, in vec2 fragCoord)');
    expect(toy.stdout).not.toContain('#version');
    // What Shadertoy wraps around the Image tab's code.
    const wrapped = `#version 300 es\nprecision highp float;\nuniform vec3 iResolution;\nuniform float iTime;\nout vec4 st_color;\n${toy.stdout}\nvoid main() { mainImage(st_color, gl_FragCoord.xy); }\n`;
    expect(glslangOk(wrapped)).toBe(true);
  });

  it('reports graph errors with the file, JSON path, node and port, exit 1, no stack', () => {
    const run = spawnCli(['compile', broken]);
    expect(run.code).toBe(1);
    expect(run.stdout).toBe('');
    expect(run.stderr).toContain(broken);
    expect(run.stderr).toContain('edges[0]');
    expect(run.stderr).toContain('"uv"');
    expect(run.stderr).toContain('"nope"');
    noStack(run.stderr);
    const missing = spawnCli(['render', join(dir, 'absent.json'), '-o', join(dir, 'x.png')]);
    expect(missing.code).toBe(1);
    expect(missing.stderr).toContain('absent.json: cannot read the graph: no such file');
    const syntax = writeGraph(dir, 'syntax.json', '{ "format": "texgraph/1",\n  "nodes": [,] }');
    const bad = spawnCli(['validate', syntax]);
    expect(bad.code).toBe(1);
    expect(bad.stderr).toMatch(/syntax\.json: .*line 2, column/);
  });

  it('renders a PNG of the requested size, and refuses bad sizes and tileable solids', () => {
    const out = join(dir, 'uv.png');
    const run = spawnCli(['render', good, '-o', out, '--size', '32x16']);
    expect(run.code).toBe(0);
    const png = PNG.sync.read(readFileSync(out));
    expect([png.width, png.height]).toEqual([32, 16]);
    // Top-left pixel: u = 0.5/32, v = 1 - 0.5/16.
    expect(png.data[0]).toBe(Math.round((0.5 / 32) * 255));
    expect(png.data[1]).toBe(Math.round((1 - 0.5 / 16) * 255));
    const big = spawnCli(['render', good, '-o', out, '--size', '20000x10']);
    expect(big.code).toBe(2);
    expect(big.stderr).toContain('--size must be WIDTHxHEIGHT');
    const tile = spawnCli(['render', good, '-o', join(dir, 't.png'), '--shape', 'sphere', '--tileable']);
    expect(tile.code).toBe(2);
    expect(tile.stderr).toContain('--tileable needs --shape slice');
    expect(existsSync(join(dir, 't.png'))).toBe(false);
    // "plane" was the slice's old name: the editor's Plane is a 3D plane, so it is refused in words
    const plane = spawnCli(['render', good, '-o', join(dir, 'p.png'), '--shape', 'plane']);
    expect(plane.code).toBe(2);
    expect(plane.stderr).toContain('the shape "plane" is now called "slice"');
    expect(spawnCli(['render', good, '-o', join(dir, 'p.png'), '--shape', 'slice', '--size', '4']).code).toBe(0);
  });

  it('renders several graphs into a folder (a batch export), going on past one that fails', () => {
    const grey = writeGraph(
      dir,
      'grey.texgraph.json',
      graph(
        [
          ['c', 'input/color', { color: [0.5, 0.5, 0.5, 1] }],
          ['out', 'output/surface'],
        ],
        ['c.out->out.color'],
      ),
    );
    const folder = join(dir, 'batch', 'out');
    const run = spawnCli(['render', good, broken, grey, '-o', folder, '--size', '8']);
    expect(run.code).toBe(1);
    // each PNG written is listed; the broken graph is reported with its file and leaves no PNG
    expect(run.stdout.trim().split('\n')).toEqual([join(folder, 'uv.png'), join(folder, 'grey.png')]);
    expect(run.stderr).toContain('broken.json');
    noStack(run.stderr);
    expect(existsSync(join(folder, 'broken.png'))).toBe(false);
    const uv = PNG.sync.read(readFileSync(join(folder, 'uv.png')));
    expect([uv.width, uv.height, uv.data[0]]).toEqual([8, 8, Math.round((0.5 / 8) * 255)]);
    // the same picture as the graph rendered on its own
    expect(spawnCli(['render', grey, '-o', join(dir, 'grey-alone.png'), '--size', '8']).code).toBe(0);
    expect(PNG.sync.read(readFileSync(join(folder, 'grey.png'))).data).toEqual(
      PNG.sync.read(readFileSync(join(dir, 'grey-alone.png'))).data,
    );
    // one graph into a folder (it ends in a slash), and two files that would write the same PNG
    const one = spawnCli(['render', good, '-o', join(dir, 'single') + '/', '--size', '4']);
    expect(one.code).toBe(0);
    expect(existsSync(join(dir, 'single', 'uv.png'))).toBe(true);
    const twin = writeGraph(join(dir, 'batch'), 'uv.json', uvGraph);
    const clash = spawnCli(['render', good, twin, '-o', join(dir, 'clash'), '--size', '4']);
    expect(clash.code).toBe(2);
    expect(clash.stderr).toContain('would both render to');
    expect(existsSync(join(dir, 'clash', 'uv.png'))).toBe(false);
  });

  it('samples points from stdin as JSON 32-bit floats', () => {
    const run = spawnCli(['sample', good, '--target', 'uv:v'], '[[0.1, 0.7, 0], [3, -2.5, 1]]');
    expect(run.code).toBe(0);
    expect(JSON.parse(run.stdout)).toEqual([Math.fround(0.7), -2.5]);
    const bad = spawnCli(['sample', good], '[[0, 0, 0], [1, "2", 3]]');
    expect(bad.code).toBe(1);
    expect(bad.stderr).toContain('stdin: [1]: expected [x, y, z]');
    noStack(bad.stderr);
  });

  it('validates graphs, naming the node and the line of its code for a GLSL error', () => {
    const ok = spawnCli(['validate', good]);
    expect(ok.code).toBe(0);
    expect(ok.stdout).toMatch(/uv\.json: ok \(\d+ shaders\)/);
    const code = 'vec4 tint(vec2 uv) {\n  vec4 c = vec4(uv, 0.0, 1.0);\n  return c * undefined_gain;\n}';
    const doc = graph(
      [
        ['uv', 'input/uv'],
        ['c', 'code', {}, { code }],
        ['out', 'output/surface'],
      ],
      ['uv.out->c.uv', 'c.out->out.color'],
    );
    const file = writeGraph(dir, 'code.json', doc);
    const run = spawnCli(['validate', good, file]);
    expect(run.code).toBe(1);
    expect(run.stdout).toContain('uv.json: ok');
    expect(run.stderr).toContain('code.json');
    expect(run.stderr).toMatch(/node "c"|node c/);
    expect(run.stderr).toContain('line 3');
    expect(run.stderr).toContain('undefined_gain');
  });
});
