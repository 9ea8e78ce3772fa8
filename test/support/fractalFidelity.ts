/**
 * How close filtered fractal sums come to a supersampled render (issue: "filtering must
 * bring the image closer to the supersampled result, not further"), through the real
 * renderer (src/node/render on Mesa). The graph: a sum of 12 octaves (lacunarity 2,
 * gain 0.5) over position x `cycles`, so `cycles` lattice cells of the first octave
 * span a 256-pixel image, mapped to grey by (sum - its mean) * 0.35 + 0.5. To run in
 * seconds, each figure renders a `size`-pixel square part of that 256-pixel image
 * (sliceRect: the same pixel footprint as the whole image), and the truth is the same
 * part rendered unfiltered at 8 x size and averaged over 8x8 blocks (the 256-pixel image
 * at 2048x2048, a part of it). Shared by test/nodes/fractalFilter.test.ts and
 * bench/fractalFilter.ts.
 */
import type { GraphDocument } from '../../src/graph/types';
import { render, type Image } from '../../src/node/render';

/** Pixels across the image whose footprint the figures use. */
export const IMAGE_PIXELS = 256;
/** Supersampling of the truth, per axis. */
export const TRUTH_SAMPLES = 8;

export type SumType = 'fractal/fbm' | 'fractal/turbulence' | 'fractal/ridged';

/** The basis's [mean, mean |n|] (basis_*_stats), for centring the grey mapping. */
const BASIS_MEANS: Readonly<Record<string, readonly [number, number]>> = {
  perlin3: [0, 0.22],
  perlin2: [0, 0.197],
  perlin4: [0, 0.211],
  perlin3_periodic: [0, 0.22],
  simplex3: [0, 0.38],
  simplex2: [0, 0.355],
  simplex4: [0, 0.226],
  value3: [0, 0.331],
  cellular_f1: [0.521, 0.521],
  cellular_f2: [0.717, 0.717],
  cellular_f2_minus_f1: [0.196, 0.196],
};

export const BASES = Object.keys(BASIS_MEANS);

/** About the sum's average, so the grey mapping keeps its bulk inside [0, 1]. */
function sumCentre(type: SumType, basis: string): number {
  const [mean, meanAbs] = BASIS_MEANS[basis];
  if (type === 'fractal/fbm') return 2 * mean;
  if (type === 'fractal/turbulence') return 2 * meanAbs;
  return 1;
}

/** The figure's graph: `type` over `basis` at `cycles` first-octave cells across the image. */
export function fidelityGraph(type: SumType, basis: string, cycles: number, filtered: boolean): GraphDocument {
  return {
    format: 'texgraph/1',
    nodes: [
      { id: 'pos', type: 'input/position', position: [0, 0], params: {} },
      { id: 'scale', type: 'math/multiply', position: [150, 0], params: { b: cycles } },
      {
        id: 'sum',
        type,
        position: [300, 0],
        params: { octaves: 12, lacunarity: 2, gain: type === 'fractal/ridged' ? 2 : 0.5, filtered },
        settings: { basis },
      },
      { id: 'k', type: 'math/multiply', position: [450, 0], params: { b: 0.35 } },
      { id: 'grey', type: 'math/add', position: [600, 0], params: { b: 0.5 - 0.35 * sumCentre(type, basis) } },
    ],
    edges: [
      { id: 'e0', from: { node: 'pos', port: 'out' }, to: { node: 'scale', port: 'a' } },
      { id: 'e1', from: { node: 'scale', port: 'out' }, to: { node: 'sum', port: 'p' } },
      { id: 'e2', from: { node: 'sum', port: 'out' }, to: { node: 'k', port: 'a' } },
      { id: 'e3', from: { node: 'k', port: 'out' }, to: { node: 'grey', port: 'a' } },
    ],
    groups: {},
  };
}

const target = { kind: 'node' as const, node: 'grey' };

/** The red channel of an image in [0, 1]. */
function grey(img: Image): Float64Array {
  const out = new Float64Array(img.width * img.height);
  for (let i = 0; i < out.length; i++) out[i] = img.data[i * 4] / 255;
  return out;
}

/** An image averaged over blocks of TRUTH_SAMPLES x TRUTH_SAMPLES pixels. */
function boxDown(img: Image): Float64Array {
  const size = img.width / TRUTH_SAMPLES;
  const out = new Float64Array(size * size);
  for (let y = 0; y < img.height; y++) {
    for (let x = 0; x < img.width; x++)
      out[Math.floor(y / TRUTH_SAMPLES) * size + Math.floor(x / TRUTH_SAMPLES)] +=
        img.data[(y * img.width + x) * 4] / 255;
  }
  return out.map((v) => v / TRUTH_SAMPLES ** 2);
}

/** One frame: the truth, the filtered and the unfiltered render of `rect`, each size x size, in [0, 1]. */
export interface Frame {
  readonly truth: Float64Array;
  readonly filtered: Float64Array;
  readonly unfiltered: Float64Array;
}

/** The three renders of `rect` (a texture-space square [x, y, w, w]) at size x size. */
export async function renderFrame(
  type: SumType,
  basis: string,
  cycles: number,
  rect: readonly [number, number, number, number],
  size: number,
): Promise<Frame> {
  const part = { width: size, height: size, sliceRect: rect, target };
  const truth = boxDown(
    await render(fidelityGraph(type, basis, cycles, false), {
      ...part,
      width: size * TRUTH_SAMPLES,
      height: size * TRUTH_SAMPLES,
    }),
  );
  const filtered = grey(await render(fidelityGraph(type, basis, cycles, true), part));
  const unfiltered = grey(await render(fidelityGraph(type, basis, cycles, false), part));
  return { truth, filtered, unfiltered };
}

/** The part of the 256-pixel image the still figures use: size pixels across, off the origin. */
export function stillRect(size: number): [number, number, number, number] {
  return [0.3, 0.55, size / IMAGE_PIXELS, size / IMAGE_PIXELS];
}

export function rmse(a: Float64Array, b: Float64Array): number {
  let s = 0;
  for (let i = 0; i < a.length; i++) s += (a[i] - b[i]) ** 2;
  return Math.sqrt(s / a.length);
}

export function stdDev(a: Float64Array): number {
  const mean = a.reduce((s, v) => s + v, 0) / a.length;
  return Math.sqrt(a.reduce((s, v) => s + (v - mean) ** 2, 0) / a.length);
}

/** RMSE of the filtered and unfiltered renders against the truth, and the three standard deviations. */
export interface Fidelity {
  readonly filtered: number;
  readonly unfiltered: number;
  readonly std: { readonly truth: number; readonly filtered: number; readonly unfiltered: number };
}

export async function fidelity(type: SumType, basis: string, cycles: number, size: number): Promise<Fidelity> {
  const f = await renderFrame(type, basis, cycles, stillRect(size), size);
  return {
    filtered: rmse(f.filtered, f.truth),
    unfiltered: rmse(f.unfiltered, f.truth),
    std: { truth: stdDev(f.truth), filtered: stdDev(f.filtered), unfiltered: stdDev(f.unfiltered) },
  };
}

/** Mean frame-to-frame change of each animation (truth, filtered, unfiltered), in [0, 1] units. */
export interface Shimmer {
  readonly truth: number;
  readonly filtered: number;
  readonly unfiltered: number;
}

/**
 * A slow zoom-out: `frames` frames, each showing 2% more of the texture than the one
 * before around a fixed centre, starting at the footprint of `cycles` cells across
 * `IMAGE_PIXELS`; the mean absolute change of a pixel from one frame to the next.
 */
export async function shimmer(
  type: SumType,
  basis: string,
  cycles: number,
  size: number,
  frames: number,
): Promise<Shimmer> {
  const sequence: Frame[] = [];
  for (let t = 0; t < frames; t++) {
    const width = (size / IMAGE_PIXELS) * 1.02 ** t;
    sequence.push(await renderFrame(type, basis, cycles, [0.4 - width / 2, 0.6 - width / 2, width, width], size));
  }
  const change = (key: keyof Frame) => {
    let s = 0;
    for (let t = 1; t < frames; t++) {
      const a = sequence[t - 1][key];
      const b = sequence[t][key];
      for (let i = 0; i < a.length; i++) s += Math.abs(b[i] - a[i]);
    }
    return s / ((frames - 1) * size * size);
  };
  return { truth: change('truth'), filtered: change('filtered'), unfiltered: change('unfiltered') };
}
