/**
 * `npm pack` gives a package that installs into a fresh project and works there.
 *
 * The working tree is copied to a temporary folder (so the build never touches this
 * checkout's dist/) and packed there: `prepare` builds dist/node, `prepack` dist/lib and the
 * declaration rollups. The tarball is installed into a new project as a user's
 * `npm install` would: the cache first, the registry for what it lacks (a fresh machine's
 * cache holds only what `npm ci` fetched). Its `install` script builds the native Mesa
 * addon with node-gyp (npm's nodedir points at the system Node headers). From that
 * project the test then uses:
 *   - the Node API (`texgraph/node`): parse, compile, render and sample, compared with
 *     this checkout's own render and sample (same Mesa, so the same bytes), and the
 *     browser API's glslFunction in Node, and the three.js helper (`texgraph/three`, with
 *     three installed beside it as its optional peer) building a material, with nothing
 *     printed on stderr;
 *   - the `texgraph` bin: a PNG render, with nothing printed on stderr;
 *   - the published types: a TypeScript file importing the three entry points type-checks;
 *   - the browser API (`texgraph`) from node_modules through Vite in Chromium: the
 *     renderer's canvas equals the Mesa render (4/255, 0.5%), and the editor mounts.
 */
import { execFile } from 'node:child_process';
import { cpSync, existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { promisify } from 'node:util';
import { PNG } from 'pngjs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { parseGraph } from '../../src/compiler/parseGraph';
import type { GraphDocument } from '../../src/graph/types';
import { comparePixels } from '../../src/node/comparePixels';
import { render } from '../../src/node/render';
import { sampleGraph } from '../../src/node/sample';
import { closeSharedDevice } from '../../src/node/sharedDevice';
import { openBrowser, type BrowserSession } from '../api/browser';
import { consumerFiles } from './consumer';

const run = promisify(execFile);
const ROOT = fileURLToPath(new URL('../../', import.meta.url));
const NPM = process.env.npm_execpath?.endsWith('npm-cli.js') ? [process.execPath, process.env.npm_execpath] : ['npm'];
let temp: string;
let app: string;
let tarball: string;

function npm(args: readonly string[], cwd: string) {
  const [cmd, ...pre] = NPM;
  return run(cmd, [...pre, ...args], {
    cwd,
    maxBuffer: 64 * 1024 * 1024,
    env: { ...process.env, npm_config_update_notifier: 'false', npm_config_fund: 'false', npm_config_audit: 'false' },
  });
}

/** Every file git would commit (tracked, or untracked and not ignored), as npm pack in this checkout would see them. */
async function copyWorkingTree(to: string): Promise<void> {
  const { stdout } = await run('git', ['ls-files', '-z', '--cached', '--others', '--exclude-standard'], {
    cwd: ROOT,
    maxBuffer: 64 * 1024 * 1024,
  });
  for (const file of stdout.split('\0')) {
    if (!file || !existsSync(join(ROOT, file))) continue;
    mkdirSync(dirname(join(to, file)), { recursive: true });
    cpSync(join(ROOT, file), join(to, file));
  }
  // The build tools (vite, tsc, API Extractor) come from this checkout.
  symlinkSync(join(ROOT, 'node_modules'), join(to, 'node_modules'), 'dir');
}

const marble = readFileSync(join(ROOT, 'public/examples/marble.json'), 'utf8');
const doc = (parseGraph(marble) as { doc: GraphDocument }).doc;

beforeAll(async () => {
  temp = mkdtempSync(join(tmpdir(), 'texgraph-pack-'));
  const source = join(temp, 'source');
  app = join(temp, 'app');
  await copyWorkingTree(source);
  const packed = await npm(['pack', '--json', '--pack-destination', temp], source);
  // The build scripts print too: the JSON report is the last thing, starting on its own line.
  const list = JSON.parse(packed.stdout.slice(packed.stdout.lastIndexOf('\n[\n') + 1)) as {
    filename: string;
    files: { path: string }[];
  }[];
  tarball = join(temp, list[0].filename);
  writeFileSync(join(temp, 'files.json'), JSON.stringify(list[0].files.map((f) => f.path)));
  mkdirSync(app);
  for (const [path, text] of Object.entries(consumerFiles({ marble, typeRoots: join(ROOT, 'node_modules/@types') }))) {
    mkdirSync(dirname(join(app, path)), { recursive: true });
    writeFileSync(join(app, path), text);
  }
  // Prefer the cache, never require it: after `npm ci` on an empty cache, the cache holds
  // the lockfile's tarballs but not the package documents an install of the tarball asks for.
  // three (and its types) at the versions this checkout uses: texgraph/three's optional peer.
  const peer = (name: string) =>
    `${name}@${(JSON.parse(readFileSync(join(ROOT, 'node_modules', name, 'package.json'), 'utf8')) as { version: string }).version}`;
  await npm(
    [
      'install',
      '--prefer-offline',
      '--no-audit',
      '--no-fund',
      '--no-save',
      tarball,
      peer('three'),
      peer('@types/three'),
    ],
    app,
  );
}, 240_000);

afterAll(() => {
  closeSharedDevice();
  if (temp) rmSync(temp, { recursive: true, force: true });
});

describe('npm pack', () => {
  it('packs the builds, the types, the addon sources and the schema, and nothing else', () => {
    const files = JSON.parse(readFileSync(join(temp, 'files.json'), 'utf8')) as string[];
    for (const f of [
      'package.json',
      'bin/texgraph.js',
      'dist/lib/texgraph.js',
      'dist/node/node.js',
      'dist/node/texgraph.js',
      'dist/texgraph.d.ts',
      'dist/texgraph-node.d.ts',
      'dist/lib/three.js',
      'dist/texgraph-three.d.ts',
      'binding.gyp',
      'native/texgraph.cc',
      'docs/texgraph-1.schema.json',
    ]) {
      expect(files).toContain(f);
    }
    expect(files.filter((f) => /^(src|test|e2e|bench|scripts|shaders|public|build)\//.test(f))).toEqual([]);
    expect(
      existsSync(join(app, 'node_modules/texgraph/build/Release/texgraph.node')),
      'the install script built the addon',
    ).toBe(true);
  });

  it('the Node API and the browser API run in Node in the installed package as in this checkout, printing nothing on stderr', async () => {
    const { stdout, stderr } = await run(process.execPath, ['node-check.mjs'], {
      cwd: app,
      maxBuffer: 64 * 1024 * 1024,
    });
    // Nothing on stderr: no deprecation warning from a dependency's resolution (DEP0151).
    expect(stderr).toBe('');
    const r = JSON.parse(stdout) as {
      glslFunction: boolean;
      ok: boolean;
      uniforms: number;
      errors: number;
      width: number;
      height: number;
      data: string;
      values: number[][];
      three: Record<string, unknown>;
    };
    expect(r.ok).toBe(true);
    // The unreal preset's names; sRGB colour, linear data; one ORM texture; DirectX green flipped.
    expect(r.three).toEqual({
      files: {
        baseColor: 'T_RustedMetal_BC.png',
        orm: 'T_RustedMetal_ORM.png',
        normal: 'T_RustedMetal_N.png',
        emission: 'T_RustedMetal_E.png',
      },
      type: 'MeshStandardMaterial',
      map: 'srgb',
      normal: '',
      roughness: '',
      sameOrm: true,
      normalScale: [1, -1],
    });
    expect(r.glslFunction).toBe(true);
    expect(r.errors).toBe(0);
    expect(r.uniforms).toBeGreaterThan(5);
    const here = await render(doc, { width: 32, height: 32 });
    expect([r.width, r.height]).toEqual([32, 32]);
    expect(Buffer.from(r.data, 'base64').equals(Buffer.from(here.data))).toBe(true);
    expect(r.values).toEqual(
      await sampleGraph(doc, [
        [0, 0, 0],
        [0.5, 0.25, 0.1],
        [-3, 2, 7],
      ]),
    );
  }, 60_000);

  it('the texgraph bin renders a PNG, printing nothing on stderr', async () => {
    const { stderr } = await run(
      join(app, 'node_modules/.bin/texgraph'),
      ['render', 'marble.json', '-o', 'marble.png', '--size', '32x32', '-q'],
      { cwd: app },
    );
    expect(stderr).toBe('');
    const png = PNG.sync.read(readFileSync(join(app, 'marble.png')));
    const here = await render(doc, { width: 32, height: 32 });
    expect(comparePixels(new Uint8Array(png.data), here.data, 32, 32).pass).toBe(true);
  }, 60_000);

  // two tsc runs over the published declarations: a minute on a quiet machine, several on a loaded one
  it('the published types check in a TypeScript project using the three entry points', async () => {
    const tsc = join(ROOT, 'node_modules/typescript/bin/tsc');
    const result = await run(process.execPath, [tsc, '-p', 'tsconfig.json'], { cwd: app }).catch(
      (e: { stdout: string }) => ({ stdout: e.stdout, failed: true }),
    );
    expect(result.stdout).toBe('');
    // And a misuse is caught: the types are real, not `any`.
    writeFileSync(join(app, 'src/wrong.ts'), "import { createRenderer } from 'texgraph';\ncreateRenderer(42);\n");
    const wrong = await run(process.execPath, [tsc, '-p', 'tsconfig.json'], { cwd: app }).catch(
      (e: { stdout: string }) => ({ stdout: e.stdout }),
    );
    expect(wrong.stdout).toMatch(/wrong\.ts.*error TS2345/);
    rmSync(join(app, 'src/wrong.ts'));
  }, 240_000);

  describe('in Chromium through Vite, importing texgraph from node_modules', () => {
    let session: BrowserSession;
    beforeAll(async () => {
      session = await openBrowser(app);
      await session.page.goto(session.url);
      await session.page.waitForFunction(() => (window as unknown as { done?: boolean }).done === true, undefined, {
        timeout: 90_000,
      });
    }, 120_000);
    afterAll(async () => session?.close());

    it('createRenderer draws the graph as the Mesa renderer does', async () => {
      const r = await session.page.evaluate(
        () => (window as unknown as { result: { ok: boolean; pixels: number[] } }).result,
      );
      expect(r.ok).toBe(true);
      const here = await render(doc, { width: 32, height: 32 });
      // gl.readPixels rows run bottom to top.
      const flipped = new Uint8Array(here.data.length);
      for (let y = 0; y < 32; y++) flipped.set(here.data.subarray(y * 128, (y + 1) * 128), (31 - y) * 128);
      const c = comparePixels(Uint8Array.from(r.pixels), flipped, 32, 32, {
        channelTolerance: 4,
        maxFailFraction: 0.005,
      });
      expect(c.failedPixels).toBe(0);
      expect(session.errors).toEqual([]);
    });

    it('createEditor mounts the editor in an element, with the graph and its previews', async () => {
      const r = await session.page.evaluate(() => {
        const w = window as unknown as {
          compiled: boolean;
          editor: { getGraph(): { nodes: unknown[] }; element: HTMLElement; destroy(): void };
        };
        const host = document.getElementById('editor')!.getBoundingClientRect();
        const own = w.editor.element.getBoundingClientRect();
        const state = {
          compiled: w.compiled,
          nodes: w.editor.getGraph().nodes.length,
          size: [own.width, own.height],
          host: [host.width, host.height],
          canvases: w.editor.element.querySelectorAll('canvas').length,
        };
        w.editor.destroy();
        return { ...state, left: document.querySelectorAll('.tg-embed').length };
      });
      expect(r).toMatchObject({ compiled: true, nodes: doc.nodes.length, left: 0 });
      expect(r.size).toEqual(r.host);
      expect(r.canvases).toBeGreaterThanOrEqual(2);
      expect(session.errors).toEqual([]);
    });
  });
});
