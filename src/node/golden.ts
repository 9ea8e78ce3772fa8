/**
 * Runs golden-image cases: renders each, compares with `<dir>/<case>.<renderer>.png`,
 * writes actual/expected/diff PNGs of failures under the results folder, and with
 * `update` rewrites only the goldens that fail or are missing. The manifest
 * (`<dir>/manifest.json`) records which renderer version made each renderer's goldens.
 */
import { readdir, readFile, unlink } from 'node:fs/promises';
import { writeFileAtomic } from './atomicOutput';
import { makeFolder } from './makeFolder';
import { join } from 'node:path';
import { PNG } from 'pngjs';
import type { DeviceInfo } from '../render/Device';
import { comparePixels, type CompareOptions } from './comparePixels';
import { MANIFEST, type GoldenCase } from './goldenCases';
import { encodePng } from './PngWriter';
import { render } from './render';
import { sharedDevice } from './sharedDevice';
import { describeDiagnostics, TexgraphError } from './TexgraphError';

/** What happened to one case. */
export type GoldenStatus = 'pass' | 'fail' | 'missing' | 'error' | 'updated' | 'created' | 'stale';

/** One case's outcome; `message` says what failed and where the images are. */
export interface GoldenResult {
  readonly name: string;
  readonly origin: string;
  readonly status: GoldenStatus;
  readonly message: string;
  readonly failedPixels?: number;
  readonly totalPixels?: number;
  readonly maxChannelDiff?: number;
}

/** Options of runGolden. */
export interface GoldenOptions extends CompareOptions {
  /** Where the goldens and the manifest live. */
  readonly dir: string;
  /** Where failure images go; test-results/golden by default. */
  readonly results?: string;
  /** Rewrite failing and missing goldens. Never set in CI. */
  readonly update?: boolean;
  /** Called after each case, and for each stale golden (status 'stale', not in the returned results). */
  readonly onResult?: (result: GoldenResult) => void;
}

/** The golden file suffix for a device: 'mesa-llvmpipe', 'mesa-softpipe', ... */
export function rendererId(info: DeviceInfo): string {
  const driver = /^(\w+)/.exec(info.renderer)?.[1]?.toLowerCase() ?? 'unknown';
  return `${info.kind === 'mesa-egl' ? 'mesa' : info.kind}-${driver}`;
}

interface Manifest {
  renderers: Record<string, { renderer: string; version: string }>;
  [key: string]: unknown;
}

async function readManifest(path: string): Promise<Manifest> {
  try {
    const m = JSON.parse(await readFile(path, 'utf8')) as Manifest;
    return { ...m, renderers: m.renderers ?? {} };
  } catch {
    return { renderers: {} };
  }
}

async function readPng(path: string): Promise<PNG | null> {
  try {
    return PNG.sync.read(await readFile(path));
  } catch (e) {
    if ((e as NodeJS.ErrnoException).code === 'ENOENT') return null;
    throw new Error(`${path}: not a readable PNG (${(e as Error).message}); delete it and run the update`);
  }
}

/** Writes atomically, so an interrupted update or a full disk never leaves a truncated golden (nor a temporary file). */
const writeAtomic = writeFileAtomic;

/**
 * Goldens of this renderer in `dir` that no case uses (a renamed example, a removed
 * node). Reported by every run; `update` deletes them.
 */
export async function staleGoldens(dir: string, cases: readonly GoldenCase[], renderer: string): Promise<string[]> {
  const suffix = `.${renderer}.png`;
  const names = new Set(cases.map((c) => c.name + suffix));
  return (await readdir(dir)).filter((f) => f.endsWith(suffix) && !names.has(f)).sort();
}

/** Runs every case; see the file comment. */
export async function runGolden(cases: readonly GoldenCase[], options: GoldenOptions): Promise<GoldenResult[]> {
  const info = sharedDevice().info;
  const id = rendererId(info);
  const results = options.results ?? join('test-results', 'golden');
  const manifestPath = join(options.dir, MANIFEST);
  const manifest = await readManifest(manifestPath);
  const out: GoldenResult[] = [];
  let wrote = false;
  for (const file of await staleGoldens(options.dir, cases, id)) {
    const path = join(options.dir, file);
    if (options.update) await unlink(path);
    options.onResult?.({
      name: file,
      origin: path,
      status: 'stale',
      message: `${path}: no case uses it${options.update ? '; deleted' : '; `npm run golden:update` deletes it'}`,
    });
  }
  const recorded = manifest.renderers[id];
  // Different Mesa/LLVM versions may round differently: say so next to a failure.
  const drift =
    recorded && (recorded.renderer !== info.renderer || recorded.version !== info.version)
      ? ` (the goldens were made with ${recorded.renderer}, ${recorded.version}; this machine has ${info.renderer}, ${info.version})`
      : '';
  for (const c of cases) {
    let result = await runCase(c, id, results, options);
    if (drift && result.status === 'fail') result = { ...result, message: result.message + drift };
    if (result.status === 'updated' || result.status === 'created') wrote = true;
    out.push(result);
    options.onResult?.(result);
  }
  if (
    wrote ||
    (options.update && (!recorded || recorded.renderer !== info.renderer || recorded.version !== info.version))
  ) {
    manifest.renderers[id] = { renderer: info.renderer, version: info.version };
    await writeAtomic(manifestPath, Buffer.from(JSON.stringify(manifest, null, 2) + '\n'));
  }
  return out;
}

async function runCase(c: GoldenCase, id: string, results: string, options: GoldenOptions): Promise<GoldenResult> {
  const base = { name: c.name, origin: c.origin };
  if (!c.doc)
    return { ...base, status: 'error', message: `${c.origin}: cannot be read: ${describeDiagnostics(c.problems)}` };
  let image;
  try {
    image = await render(c.doc, c.options);
  } catch (e) {
    const why = e instanceof TexgraphError ? e.message : String(e instanceof Error ? e.message : e);
    return { ...base, status: 'error', message: `${c.origin}: does not render: ${why}` };
  }
  const { width, height, data } = image;
  const goldenPath = join(options.dir, `${c.name}.${id}.png`);
  const expected = await readPng(goldenPath);
  if (!expected) {
    if (options.update) {
      await writeAtomic(goldenPath, encodePng(width, height, data));
      return { ...base, status: 'created', message: `${goldenPath}: created` };
    }
    await writeFailure(results, c.name, data, null, null, width, height);
    return {
      ...base,
      status: 'missing',
      message: `${goldenPath} is missing (actual image in ${results}); run \`npm run golden:update\` and review the new image`,
    };
  }
  const sameSize = expected.width === width && expected.height === height;
  const cmp = sameSize ? comparePixels(data, expected.data, width, height, options) : null;
  if (cmp?.pass)
    return {
      ...base,
      status: 'pass',
      message: `${c.name}: ok`,
      failedPixels: cmp.failedPixels,
      totalPixels: cmp.totalPixels,
      maxChannelDiff: cmp.maxChannelDiff,
    };
  if (options.update) {
    await writeAtomic(goldenPath, encodePng(width, height, data));
    return {
      ...base,
      status: 'updated',
      message: `${goldenPath}: updated${cmp ? ` (${cmp.failedPixels} of ${cmp.totalPixels} pixels differed)` : ` (size was ${expected.width}x${expected.height})`}`,
    };
  }
  await writeFailure(
    results,
    c.name,
    data,
    expected.data,
    cmp?.diff ?? null,
    width,
    height,
    expected.width,
    expected.height,
  );
  const what = cmp
    ? `${cmp.failedPixels} of ${cmp.totalPixels} pixels differ by more than ${options.channelTolerance ?? 2}/255 (largest difference ${cmp.maxChannelDiff}/255)`
    : `size ${width}x${height} differs from the golden's ${expected.width}x${expected.height}`;
  return {
    ...base,
    status: 'fail',
    message: `${c.name} (${c.origin}): ${what}; see ${join(results, c.name)}.{actual,expected,diff}.png`,
    failedPixels: cmp?.failedPixels,
    totalPixels: cmp?.totalPixels,
    maxChannelDiff: cmp?.maxChannelDiff,
  };
}

async function writeFailure(
  results: string,
  name: string,
  actual: Uint8Array,
  expected: Uint8Array | null,
  diff: Uint8Array | null,
  w: number,
  h: number,
  ew = w,
  eh = h,
): Promise<void> {
  makeFolder(results);
  await writeAtomic(join(results, `${name}.actual.png`), encodePng(w, h, actual));
  if (expected) await writeAtomic(join(results, `${name}.expected.png`), encodePng(ew, eh, expected));
  if (diff) await writeAtomic(join(results, `${name}.diff.png`), encodePng(w, h, diff));
}
