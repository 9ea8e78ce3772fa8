// Failures that lose nothing: a shader the driver refuses, an impossible size, missing
// Mesa drivers, a full disk and an unwritable folder each give a clear message on stderr
// and a non-zero exit, and never leave a file (nor a temporary one) under the output's
// name; an older file of that name is left as it was. Graphs of a future format are
// refused; unknown node types are kept as placeholders that only matter when needed.
import { spawnSync } from 'node:child_process';
import {
  existsSync,
  mkdirSync,
  mkdtempSync,
  readdirSync,
  readFileSync,
  rmSync,
  statSync,
  writeFileSync,
} from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { Writable } from 'node:stream';
import { PNG } from 'pngjs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { GraphDocument, NodeInstance } from '../../src/graph/types';
import { EglDevice } from '../../src/node/EglDevice';
import { render, renderToPng } from '../../src/node/render';
import { closeSharedDevice } from '../../src/node/sharedDevice';
import { TexgraphError } from '../../src/node/TexgraphError';
import { runCli } from '../cli/runCli';

let dir: string;
const file = (name: string) => join(dir, name);
const write = (name: string, doc: unknown) => {
  writeFileSync(file(name), typeof doc === 'string' ? doc : JSON.stringify(doc));
  return file(name);
};
/** Files in a folder other than the inputs this suite wrote. */
const outputs = (folder: string) => readdirSync(folder).filter((n) => !n.endsWith('.json'));

const node = (id: string, type: string, extra: Partial<NodeInstance> = {}): NodeInstance => ({
  id,
  type,
  position: [0, 0],
  params: {},
  ...extra,
});
const GOOD: GraphDocument = {
  format: 'texgraph/1',
  nodes: [node('uv', 'input/uv'), node('out', 'output/surface')],
  edges: [{ id: 'e', from: { node: 'uv', port: 'out' }, to: { node: 'out', port: 'color' } }],
  groups: {},
};
/** Passes texgraph's checks, but the return type is wrong: only the GLSL compiler sees it. */
const BAD_GLSL: GraphDocument = {
  ...GOOD,
  nodes: [node('bad', 'code', { code: 'float f(float x) { return vec3(x); }' }), node('out', 'output/surface')],
  edges: [{ id: 'e', from: { node: 'bad', port: 'out' }, to: { node: 'out', port: 'color' } }],
};

beforeAll(() => {
  dir = mkdtempSync(join(tmpdir(), 'texgraph-failures-'));
});
afterAll(() => {
  closeSharedDevice();
  rmSync(dir, { recursive: true, force: true });
});

describe('texgraph render and compile failures', { timeout: 120_000 }, () => {
  it('a shader the driver refuses: exit 1, the node named, no file', async () => {
    const out = file('bad.png');
    const r = await runCli(['render', write('bad.json', BAD_GLSL), '-o', out, '--size', '16']);
    expect(r.code).toBe(1);
    expect(r.stderr).toMatch(/node bad/);
    expect(r.stderr).not.toMatch(/\n\s+at .*:\d+/);
    expect(existsSync(out)).toBe(false);
    expect(outputs(dir)).toEqual([]);
  });

  it('sizes beyond the limit: exit 2 with the limit, before anything is written', async () => {
    const out = file('huge.png');
    for (const size of ['100000x100000', '16385x1', '0x10', '12x-3']) {
      const r = await runCli(['render', write('good.json', GOOD), '-o', out, '--size', size]);
      expect(r.code, size).toBe(2);
      expect(r.stderr).toMatch(/--size must be WIDTHxHEIGHT with whole numbers from 1 to 16384/);
    }
    expect(outputs(dir)).toEqual([]);
  });

  it('a full disk (/dev/full): exit 3 saying so, and the device is still a device', async () => {
    const good = write('good.json', GOOD);
    for (const args of [
      ['render', good, '-o', '/dev/full', '--size', '64'],
      ['compile', good, '-o', '/dev/full'],
    ]) {
      const r = await runCli(args);
      expect(r.code, args[0]).toBe(3);
      expect(r.stderr).toMatch(/\/dev\/full: cannot write: the disk is full/);
    }
    expect(statSync('/dev/full').isCharacterDevice()).toBe(true);
  });

  it('a folder that does not exist, a file used as a folder, a read-only one: exit 3, nothing written', async () => {
    const good = write('good.json', GOOD);
    const cases: [string, RegExp][] = [
      [join(dir, 'missing', 'out.png'), /does not exist: create it first/],
      ['/dev/null/out.png', /is not a folder/],
      [join(dir, 'sub'), /that is a folder/],
    ];
    mkdirSync(join(dir, 'sub'), { recursive: true });
    if (process.getuid?.() === 0) cases.push(['/sys/texgraph-out.png', /permission denied|read-only/]);
    for (const [out, message] of cases) {
      for (const args of [
        ['render', good, '-o', out, '--size', '8'],
        ['compile', good, '-o', out],
      ]) {
        const r = await runCli(args);
        expect(r.code, `${args[0]} ${out}`).toBe(3);
        expect(r.stderr).toMatch(message);
      }
    }
    rmSync(join(dir, 'sub'), { recursive: true });
    expect(outputs(dir)).toEqual([]);
  });

  it('a success leaves exactly the output, a complete PNG, and replaces an older one', async () => {
    const out = file('ok.png');
    writeFileSync(out, 'an older file');
    const r = await runCli(['render', write('good.json', GOOD), '-o', out, '--size', '24x16']);
    expect(r.code, r.stderr).toBe(0);
    const png = PNG.sync.read(readFileSync(out));
    expect([png.width, png.height]).toEqual([24, 16]);
    expect(outputs(dir)).toEqual(['ok.png']);
    rmSync(out);
  });

  it('a failed render keeps an older file of the same name as it was', async () => {
    const out = file('keep.png');
    writeFileSync(out, 'the last good render');
    const r = await runCli(['render', write('bad.json', BAD_GLSL), '-o', out, '--size', '16']);
    expect(r.code).toBe(1);
    expect(readFileSync(out, 'utf8')).toBe('the last good render');
    expect(outputs(dir)).toEqual(['keep.png']);
    rmSync(out);
  });
});

// A real full disk mid-write: a 64 KiB tmpfs. Mounting needs root; elsewhere /dev/full above stands in.
const canMount = (() => {
  if (process.platform !== 'linux' || process.getuid?.() !== 0) return false;
  const probe = mkdtempSync(join(tmpdir(), 'texgraph-mount-'));
  const ok = spawnSync('mount', ['-t', 'tmpfs', '-o', 'size=64k', 'tmpfs', probe]).status === 0;
  if (ok) spawnSync('umount', [probe]);
  rmSync(probe, { recursive: true, force: true });
  return ok;
})();

describe.runIf(canMount)('a disk that fills up during the write (tmpfs)', { timeout: 120_000 }, () => {
  let small: string;
  beforeAll(() => {
    small = mkdtempSync(join(tmpdir(), 'texgraph-full-'));
    expect(spawnSync('mount', ['-t', 'tmpfs', '-o', 'size=64k', 'tmpfs', small]).status).toBe(0);
  });
  afterAll(() => {
    spawnSync('umount', [small]);
    rmSync(small, { recursive: true, force: true });
  });

  it('render: exit 3 saying the disk is full; the folder holds only the older file, unchanged', async () => {
    const out = join(small, 'out.png');
    writeFileSync(out, 'older');
    const r = await runCli(['render', write('good.json', GOOD), '-o', out, '--size', '512', '--level', '0']);
    expect(r.code).toBe(3);
    expect(r.stderr).toMatch(/out\.png: cannot write: the disk is full/);
    expect(readdirSync(small)).toEqual(['out.png']);
    expect(readFileSync(out, 'utf8')).toBe('older');
  });

  it('compile -o: the same', async () => {
    const out = join(small, 'out.glsl');
    writeFileSync(join(small, 'filler'), Buffer.alloc(60 * 1024));
    const r = await runCli(['compile', write('good.json', GOOD), '-o', out]);
    expect(r.code).toBe(3);
    expect(r.stderr).toMatch(/disk is full/);
    expect(readdirSync(small).sort()).toEqual(['filler', 'out.png']);
  });
});

/** Runs the CLI in a fresh process (the EGL driver is chosen when the process first loads it). */
function spawnTexgraph(args: readonly string[], env: Record<string, string>): { code: number | null; stderr: string } {
  const run = spawnSync(process.execPath, ['--no-deprecation', '--import', 'tsx', 'src/cli/texgraph.ts', ...args], {
    encoding: 'utf8',
    timeout: 90_000,
    env: { ...process.env, ...env },
  });
  return { code: run.status, stderr: run.stderr };
}

describe('missing Mesa drivers', { timeout: 180_000 }, () => {
  const broken: Record<string, string>[] = [
    { LIBGL_DRIVERS_PATH: '/nonexistent', MESA_LOADER_DRIVER_OVERRIDE: 'none' },
    { __EGL_VENDOR_LIBRARY_DIRS: '/nonexistent' },
  ];
  for (const env of broken) {
    it(`${Object.entries(env)
      .map(([k, v]) => `${k}=${v}`)
      .join(' ')}: render exits 3 with what to install, no file`, () => {
      const out = file('nodriver.png');
      const r = spawnTexgraph(['render', write('good.json', GOOD), '-o', out, '--size', '8'], env);
      expect(r.code, r.stderr).toBe(3);
      expect(r.stderr).toMatch(/cannot start the headless renderer: EGL: .*(Mesa|DRI)/);
      expect(r.stderr).not.toMatch(/\n\s+at .*:\d+/);
      expect(existsSync(out)).toBe(false);
      expect(outputs(dir)).toEqual([]);
    });
  }
});

describe('importing', { timeout: 120_000 }, () => {
  it('a future format version: exit 1, saying to update texgraph, nothing written', async () => {
    const out = file('future.png');
    const r = await runCli([
      'render',
      write('future.json', { ...GOOD, format: 'texgraph/2' }),
      '-o',
      out,
      '--size',
      '8',
    ]);
    expect(r.code).toBe(1);
    expect(r.stderr).toMatch(
      /future\.json: format: this file is texgraph\/2, newer than this version of texgraph \(texgraph\/1\): update texgraph to open it/,
    );
    expect(existsSync(out)).toBe(false);
  });

  it('an unknown node type nothing needs: a warning, and the render goes ahead', async () => {
    const doc = {
      ...GOOD,
      nodes: [...GOOD.nodes, node('later', 'noise/gabor', { params: { scale: 2 } })],
      edges: [...GOOD.edges, { id: 'e2', from: { node: 'uv', port: 'out' }, to: { node: 'later', port: 'p' } }],
    };
    const out = file('placeholder.png');
    const r = await runCli(['render', write('placeholder.json', doc), '-o', out, '--size', '8']);
    expect(r.code, r.stderr).toBe(0);
    expect(r.stderr).toMatch(
      /warning: nodes\[2\]\.type: node "later" has unknown type "noise\/gabor": kept as a placeholder/,
    );
    expect(PNG.sync.read(readFileSync(out)).width).toBe(8);
    rmSync(out);
  });

  it('an unknown node type the output needs: exit 1 naming it, nothing written', async () => {
    const doc = {
      ...GOOD,
      nodes: [node('later', 'noise/gabor'), node('out', 'output/surface')],
      edges: [{ id: 'e', from: { node: 'later', port: 'out' }, to: { node: 'out', port: 'color' } }],
    };
    const out = file('needed.png');
    const r = await runCli(['render', write('needed.json', doc), '-o', out, '--size', '8']);
    expect(r.code).toBe(1);
    expect(r.stderr).toMatch(/later/);
    expect(r.stderr).toMatch(/unknown node type "noise\/gabor"/);
    expect(existsSync(out)).toBe(false);
  });

  it('names with terminal escapes and line breaks are printed escaped, one problem per line', async () => {
    const evil = '\u001b[2J\u001b]0;pwned\u0007\nfake: line\r';
    const doc = {
      ...GOOD,
      edges: [...GOOD.edges, { id: 'e2', from: { node: 'uv', port: evil }, to: { node: 'out', port: evil } }],
    };
    const r = await runCli(['compile', write('evil.json', doc)]);
    expect(r.code).toBe(1);
    expect(r.stderr).not.toMatch(/[\u0000-\u0009\u000b-\u001f\u007f]/);
    expect(r.stderr).toContain('\\u{1b}[2J');
    expect(
      r.stderr
        .trim()
        .split('\n')
        .every((l) => l.startsWith(file('evil.json'))),
    ).toBe(true);
  });
});

describe('the Node API', { timeout: 120_000 }, () => {
  it('render() refuses an image too large for memory before allocating it, pointing to renderToPng', async () => {
    const rss = process.memoryUsage().rss;
    const error = await render(GOOD, { width: 65536, height: 65536 }).catch((e: unknown) => e);
    expect(error).toBeInstanceOf(TexgraphError);
    expect((error as Error).message).toMatch(/needs 16\.0 GiB in memory.*use renderToPng/);
    // not even a part of the 16 GiB was allocated (a render of it would have grown by GiBs)
    expect(process.memoryUsage().rss - rss).toBeLessThan(256 * 2 ** 20);
    await expect(render(GOOD, { width: 100_000, height: 100_000 })).rejects.toThrow(/1 GiB|65536/);
  });

  it('a target beyond GL_MAX_RENDERBUFFER_SIZE is refused with the limit and what to do', () => {
    const device = new EglDevice();
    try {
      expect(() => device.createTarget(100_000, 100_000, 'rgba8')).toThrow(
        /100000x100000 target is not possible.*GL_MAX_RENDERBUFFER_SIZE \(\d+\); render larger images in tiles/,
      );
    } finally {
      device.dispose();
    }
  });

  it("renderToPng rejects with the stream's error when writing fails part-way (no hang)", async () => {
    let total = 0;
    const counter = new Writable({ write: (chunk: Buffer, _e, callback) => ((total += chunk.length), callback()) });
    await renderToPng(GOOD, counter, { width: 256, height: 256, tileSize: 32 });
    expect(total).toBeGreaterThan(100);
    // At the start, in the middle, and in the last chunk (IEND).
    for (const after of [0, Math.floor(total / 2), total - 4]) {
      let written = 0;
      const out = new Writable({
        write(chunk: Buffer, _encoding, callback) {
          written += chunk.length;
          callback(
            written > after
              ? Object.assign(new Error('ENOSPC: no space left on device, write'), { code: 'ENOSPC' })
              : null,
          );
        },
      });
      await expect(renderToPng(GOOD, out, { width: 256, height: 256, tileSize: 32 })).rejects.toThrow(/ENOSPC/);
    }
  });
});
