// PNG export: what `texgraph render` adds to the render when it writes a 2048x2048 PNG of
// the fBm (bench/fbmGraph.ts).
//  - the CLI's marginal time: the whole process at 2048x2048 minus at 16x16 (same graph,
//    same run), so start-up, compile and link cancel out and what is left is drawing,
//    reading back, filtering, deflating and writing. Target: at most 1.5x the end-to-end
//    render (compile, draw, read back; as in bench/render.ts) measured in this run.
//  - the same with --level 6, which filters every row with Paeth as the default did
//    before the default became level 2 with Up, and the files' sizes. Target: the default
//    file at most 1.3x the size of the --level 6 one.
//  - encoding alone (filter and deflate of rendered pixels, in this process): the old
//    default against the new one.
// Each figure is the best of its runs; the runs alternate so machine load hits all alike.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { Writable } from 'node:stream';
import { fileURLToPath } from 'node:url';
import { compile } from '../src/compiler/compile';
import { EglDevice } from '../src/node/EglDevice';
import { DEFAULT_PNG_LEVEL, PngWriter, type PngWriterOptions } from '../src/node/PngWriter';
import { renderStrips } from '../src/node/renderStrips';
import { uniformInputs } from '../src/render/uniformInputs';
import type { Bench, Figure } from './bench';
import { fbmGraph } from './fbmGraph';
import { SIZE, texgraphRun, VERTEX } from './render';

const RUNS = 5;
const best = (values: readonly number[]) => Math.min(...values);
const cli = fileURLToPath(new URL('../src/cli/texgraph.ts', import.meta.url));

/** Wall time in ms of one `texgraph render` process, and the size of what it wrote. */
function cliRender(
  graph: string,
  out: string,
  size: number,
  extra: readonly string[] = [],
): { ms: number; bytes: number } {
  const start = performance.now();
  const run = spawnSync(
    process.execPath,
    ['--no-deprecation', '--import', 'tsx', cli, 'render', graph, '-o', out, '--size', String(size), '-q', ...extra],
    { encoding: 'utf8' },
  );
  const ms = performance.now() - start;
  if (run.status !== 0) throw new Error(`texgraph render failed: ${run.stderr}`);
  return { ms, bytes: statSync(out).size };
}

/** The fBm's pixels as GL reads them back: strips, bottom row first. */
async function fbmStrips(device: EglDevice): Promise<{ data: Uint8Array; rows: number }[]> {
  const result = compile(fbmGraph);
  const linked = device.createProgram(VERTEX, result.source);
  if (!linked.ok) throw new Error(linked.error.log);
  const strips: { data: Uint8Array; rows: number }[] = [];
  const job = {
    program: linked.program,
    uniforms: uniformInputs(result.uniforms),
    view: { shape: 'slice' as const },
    width: SIZE,
    height: SIZE,
  };
  await renderStrips(device, job, (strip, _top, rows) => void strips.push({ data: strip.slice(), rows }), {
    maxStripBytes: 4 << 20,
  });
  device.deleteProgram(linked.program);
  return strips;
}

/** Encodes the strips into a counting stream: [ms, bytes]. */
async function encode(
  strips: readonly { data: Uint8Array; rows: number }[],
  options: PngWriterOptions,
): Promise<[number, number]> {
  let bytes = 0;
  const out = new Writable({ write: (chunk: Buffer, _encoding, callback) => ((bytes += chunk.length), callback()) });
  const start = performance.now();
  const writer = new PngWriter(out, SIZE, SIZE, options);
  for (const s of strips) await writer.writeRows(s.data, s.rows, 'bottom-up');
  await writer.end();
  return [performance.now() - start, bytes];
}

const bench: Bench = {
  name: 'render: PNG export',
  async run() {
    const dir = mkdtempSync(join(tmpdir(), 'texgraph-bench-png-'));
    const graph = join(dir, 'fbm.json');
    writeFileSync(graph, JSON.stringify(fbmGraph));
    const device = new EglDevice();
    const endToEnd: number[] = [];
    const small: number[] = [];
    const large: { ms: number; bytes: number }[] = [];
    const old: { ms: number; bytes: number }[] = [];
    for (let i = 0; i < RUNS; i++) {
      endToEnd.push((await texgraphRun(device, { shape: 'slice' }))[0]);
      small.push(cliRender(graph, join(dir, 'small.png'), 16).ms);
      large.push(cliRender(graph, join(dir, 'large.png'), SIZE));
      old.push(cliRender(graph, join(dir, 'old.png'), SIZE, ['--level', '6']));
    }
    const strips = await fbmStrips(device);
    device.dispose();
    const encodeNew: [number, number][] = [];
    const encodeOld: [number, number][] = [];
    for (let i = 0; i < 3; i++) {
      encodeNew.push(await encode(strips, {}));
      encodeOld.push(await encode(strips, { level: 6, filter: 'paeth' }));
    }
    rmSync(dir, { recursive: true, force: true });
    const e2e = best(endToEnd);
    const marginal = best(large.map((r) => r.ms)) - best(small);
    const marginalOld = best(old.map((r) => r.ms)) - best(small);
    const sizeNew = large[0].bytes;
    const sizeOld = old[0].bytes;
    const ratio = marginal / e2e;
    const sizeRatio = sizeNew / sizeOld;
    const figures: Figure[] = [
      {
        label: 'texgraph end to end (compile, draw, read back)',
        value: e2e,
        unit: 'ms',
        note: `${SIZE}x${SIZE}, best of ${RUNS}, this run`,
      },
      {
        label: `CLI render ${SIZE}x${SIZE} minus 16x16 (default, level ${DEFAULT_PNG_LEVEL}, Up)`,
        value: marginal,
        unit: 'ms',
        note: `best of ${RUNS} processes each`,
      },
      {
        label: 'CLI marginal PNG time / end to end',
        value: ratio,
        unit: 'x',
        note: `target <= 1.5: ${ratio <= 1.5 ? 'met' : 'NOT met'}`,
      },
      {
        label: `CLI render ${SIZE}x${SIZE} --level 6 (Paeth, the old default) minus 16x16`,
        value: marginalOld,
        unit: 'ms',
        note: `${(marginalOld / e2e).toFixed(2)}x the end to end`,
      },
      { label: 'PNG size, default', value: sizeNew / 1e6, unit: 'MB' },
      { label: 'PNG size, --level 6 (old default)', value: sizeOld / 1e6, unit: 'MB' },
      {
        label: 'PNG size default / old default',
        value: sizeRatio,
        unit: 'x',
        note: `target <= 1.3: ${sizeRatio <= 1.3 ? 'met' : 'NOT met'}`,
      },
      {
        label: 'encode only, default (filter + deflate, in process)',
        value: best(encodeNew.map((r) => r[0])),
        unit: 'ms',
        note: `${(encodeNew[0][1] / 1e6).toFixed(2)} MB`,
      },
      {
        label: 'encode only, old default (level 6, Paeth)',
        value: best(encodeOld.map((r) => r[0])),
        unit: 'ms',
        note: `${(encodeOld[0][1] / 1e6).toFixed(2)} MB`,
      },
    ];
    return figures;
  },
};
export default bench;
