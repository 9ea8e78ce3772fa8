// Rendering throughput: 3D Perlin fBm, 8 octaves, 2048x2048 (bench/fbmGraph.ts).
//  - texgraph end to end through the addon: graph compile, GL compile and link, draw,
//    read back (PNG encoding excluded), each run with a new program; and warm frames
//    (draw + read back with the program linked).
//  - fastnoise-lite computing the same fBm (Perlin, FBm, 8 octaves, lacunarity 2, gain 0.5)
//    on the CPU in this process. Target: texgraph >= 10x.
//  - the ceiling: bench/ceiling.c, the same vertex and fragment shaders and uniforms on the
//    same kind of EGL context with nothing else. Target: texgraph end to end >= 0.8 of it.
//  - the same render with the slice depth as a uniform (as the editor draws it) instead of
//    baked into the vertex stage (as the CLI draws it), to show what the constant saves.
//  - peak RSS of a 16384x16384 render to PNG in a child process. Target: < 512 MiB.
//    TEXGRAPH_BENCH_BIG=0 skips it (about two minutes on two cores).
// Runs alternate texgraph and the ceiling so machine load hits both alike; each figure is
// the best of the runs (on a shared machine the least disturbed run is the truest).
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import FastNoiseLite from 'fastnoise-lite';
import { compile } from '../src/compiler/compile';
import { EglDevice } from '../src/node/EglDevice';
import { renderStrips } from '../src/node/renderStrips';
import { uniformInputs } from '../src/render/uniformInputs';
import { viewVertexShader, type SurfaceView } from '../src/render/surfaceView';
import type { Bench, Figure } from './bench';
import { FBM_OCTAVES, FBM_SCALE, fbmGraph } from './fbmGraph';

export const SIZE = 2048;
const RUNS = 7;
const best = (values: readonly number[]) => Math.min(...values);
const PIXELS = SIZE * SIZE;
const here = fileURLToPath(new URL('.', import.meta.url));
const mpx = (ms: number) => PIXELS / 1e6 / (ms / 1000);

/** Sum of all bytes, the ceiling program's checksum. */
function byteSum(data: Uint8Array): number {
  let s = 0;
  for (let i = 0; i < data.length; i++) s += data[i];
  return s;
}

/** The vertex stage `texgraph render` uses for the plane. */
export const VERTEX = viewVertexShader({ shape: 'slice' }, undefined, { fixedDepth: true });

/** One texgraph end-to-end render with a fresh program, then a warm frame: [end-to-end ms, warm ms, checksum]. */
export function texgraphRun(device: EglDevice, view: SurfaceView, vertex = VERTEX): Promise<[number, number, number]> {
  const start = performance.now();
  const result = compile(fbmGraph);
  const linked = device.createProgram(vertex, result.source);
  if (!linked.ok) throw new Error(linked.error.log);
  const job = { program: linked.program, uniforms: uniformInputs(result.uniforms), view, width: SIZE, height: SIZE };
  let strip: Uint8Array = new Uint8Array(0);
  return renderStrips(device, job, (s) => void (strip = s)).then(async () => {
    const cold = performance.now() - start;
    const warmStart = performance.now();
    await renderStrips(device, job, () => undefined);
    const warm = performance.now() - warmStart;
    device.deleteProgram(linked.program);
    return [cold, warm, byteSum(strip)];
  });
}

/** Uniform arguments for the ceiling program, from the compiled bindings. */
function ceilingArgs(): string[] {
  const result = compile(fbmGraph);
  const params = result.uniforms.map((u) => {
    const v = typeof u.value === 'boolean' ? [u.value ? 1 : 0] : typeof u.value === 'number' ? [u.value] : [...u.value];
    return u.type === 'int' || u.type === 'bool' ? `i:${u.name}=${v[0]}` : `${u.name}=${v.join(',')}`;
  });
  return [...params, 'tg_tile=1,1,0,0', 'tg_sliceRect=0,0,1,1'];
}

function ceilingRun(binary: string, vertex: string, shader: string): [number, number, number] {
  const out = execFileSync(binary, [vertex, shader, String(SIZE), String(SIZE), '3', ...ceilingArgs()], {
    encoding: 'utf8',
  });
  const r = JSON.parse(out) as { compileMs: number; firstFrameMs: number; frameMs: number[]; checksum: number };
  return [r.compileMs + r.firstFrameMs, Math.min(r.frameMs[1], r.frameMs[2]), r.checksum];
}

function fastNoiseMs(): number {
  const noise = new FastNoiseLite(1337);
  noise.SetNoiseType(FastNoiseLite.NoiseType.Perlin);
  noise.SetFractalType(FastNoiseLite.FractalType.FBm);
  noise.SetFractalOctaves(FBM_OCTAVES);
  noise.SetFractalLacunarity(2);
  noise.SetFractalGain(0.5);
  noise.SetFrequency(1);
  const out = new Uint8Array(PIXELS * 4);
  const start = performance.now();
  for (let y = 0; y < SIZE; y++) {
    const py = ((y + 0.5) / SIZE) * FBM_SCALE;
    for (let x = 0; x < SIZE; x++) {
      const v = noise.GetNoise(((x + 0.5) / SIZE) * FBM_SCALE, py, 0);
      const g = Math.round(Math.min(1, Math.max(0, v * 0.5 + 0.5)) * 255);
      const i = (y * SIZE + x) * 4;
      out[i] = out[i + 1] = out[i + 2] = g;
      out[i + 3] = 255;
    }
  }
  return performance.now() - start;
}

function bigRender(): { ms: number; maxRssMiB: number } | null {
  if (process.env.TEXGRAPH_BENCH_BIG === '0') return null;
  const run = spawnSync(
    process.execPath,
    ['--no-deprecation', '--import', 'tsx', join(here, 'bigRender.ts'), '16384'],
    { encoding: 'utf8' },
  );
  if (run.status !== 0) throw new Error(`16384x16384 render failed: ${run.stderr}`);
  return JSON.parse(run.stdout.trim().split('\n').pop() as string) as { ms: number; maxRssMiB: number };
}

const bench: Bench = {
  name: 'render',
  async run() {
    const dir = mkdtempSync(join(tmpdir(), 'texgraph-bench-'));
    const binary = join(dir, 'ceiling');
    execFileSync('cc', ['-O2', '-o', binary, join(here, 'ceiling.c'), '-lEGL', '-lGLESv2']);
    const shader = join(dir, 'fbm.frag');
    writeFileSync(shader, compile(fbmGraph).source);
    const vertex = join(dir, 'plane.vert');
    writeFileSync(vertex, VERTEX);
    const device = new EglDevice();
    const view: SurfaceView = { shape: 'slice' };
    const tg: [number, number, number][] = [];
    const ceiling: [number, number, number][] = [];
    const uniformDepth: [number, number, number][] = [];
    for (let i = 0; i < RUNS; i++) {
      tg.push(await texgraphRun(device, view));
      ceiling.push(ceilingRun(binary, vertex, shader));
      uniformDepth.push(await texgraphRun(device, view, viewVertexShader(view)));
    }
    device.dispose();
    // Both must have drawn the same image, or the comparison means nothing.
    if (tg[0][2] !== ceiling[0][2])
      throw new Error(
        `the ceiling program drew a different image (byte sum ${ceiling[0][2]} vs texgraph's ${tg[0][2]})`,
      );
    const cpu = best([fastNoiseMs(), fastNoiseMs()]);
    const tgCold = best(tg.map((r) => r[0]));
    const tgWarm = best(tg.map((r) => r[1]));
    const cCold = best(ceiling.map((r) => r[0]));
    const cWarm = best(ceiling.map((r) => r[1]));
    const figures: Figure[] = [
      {
        label: 'texgraph end to end (compile, draw, read back)',
        value: tgCold,
        unit: 'ms',
        note: `${mpx(tgCold).toFixed(1)} Mpx/s, ${SIZE}x${SIZE}, best of ${RUNS}`,
      },
      {
        label: 'texgraph warm frame (draw, read back)',
        value: tgWarm,
        unit: 'ms',
        note: `${mpx(tgWarm).toFixed(1)} Mpx/s`,
      },
      { label: 'fastnoise-lite (same fBm, CPU, JS)', value: cpu, unit: 'ms', note: `${mpx(cpu).toFixed(2)} Mpx/s` },
      { label: 'texgraph end to end / fastnoise-lite', value: cpu / tgCold, unit: 'x', note: 'target >= 10' },
      { label: 'texgraph warm / fastnoise-lite', value: cpu / tgWarm, unit: 'x' },
      {
        label: 'ceiling: C on the same EGL context, end to end',
        value: cCold,
        unit: 'ms',
        note: `${mpx(cCold).toFixed(1)} Mpx/s`,
      },
      { label: 'ceiling: C warm frame', value: cWarm, unit: 'ms', note: `${mpx(cWarm).toFixed(1)} Mpx/s` },
      { label: 'texgraph end to end / ceiling (speed)', value: cCold / tgCold, unit: 'x', note: 'target >= 0.8' },
      { label: 'texgraph warm / ceiling warm (speed)', value: cWarm / tgWarm, unit: 'x' },
      {
        label: 'warm frame, slice depth as a uniform',
        value: best(uniformDepth.map((r) => r[1])),
        unit: 'ms',
        note: "the editor's plane vertex stage; the lines above bake depth 0 in",
      },
    ];
    const big = bigRender();
    if (big) {
      figures.push({
        label: '16384x16384 render to PNG: peak RSS',
        value: big.maxRssMiB,
        unit: 'MiB',
        note: 'target < 512; child process, tsx loader included',
      });
      figures.push({
        label: '16384x16384 render to PNG: time',
        value: big.ms / 1000,
        unit: 's',
        note: `${((16384 * 16384) / 1e6 / (big.ms / 1000)).toFixed(1)} Mpx/s at the default PNG level`,
      });
    }
    return figures;
  },
};
export default bench;
