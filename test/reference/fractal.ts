/**
 * The fractal sums, ported from the formulas the GLSL implements (see
 * shaders/fractal/*.glsl), over any basis function of (x, y, z, w) and a period:
 * - fbm: sum of gain^i * noise(lacunarity^i p) (Musgrave's fBm in "Texturing and
 *   Modeling", with gain = lacunarity^-H);
 * - turbulence: the same sum of |noise| (Perlin, "An Image Synthesizer", 1985);
 * - ridged: Musgrave's RidgedMultifractal (Texturing and Modeling, ch. 16): signal =
 *   (offset - |noise|)^2, each octave weighted by clamp(previous signal * gain, 0, 1),
 *   amplitudes lacunarity^(-H i).
 * Octave i samples its basis at (p, w) * lacunarity^i + fract((i + 1) * the R4 sequence's
 * constants) (tg_fractal_octave_shift), and is weighted by clamp(octaves - i, 0, 1) (fractional octaves blend the last
 * one). When filtered, an octave whose lattice cells the footprint spans x of
 * (footprint * lacunarity^i) is the average of an N x N grid over the pixel (p + the
 * grid cell centres along dx and dy), scaled towards the octave's mean by the basis's
 * share at x / N: N = 1 up to the basis's onset, 2 up to twice it, 3 up to 8 times it
 * (and below 8 cells), else the mean (`stats`: the basis's mean, mean |n| and mean n^2;
 * `filter`: its shares and onsets; basis_*_stats and basis_*_filter in the GLSL).
 * Ridged carries eight weight chains through the octaves that no sample resolves. At most
 * 16 octaves.
 */

/** A basis noise of (x, y, z, w) with an optional lattice period (tileable bases only use it). */
export type Basis = (q: readonly [number, number, number, number], period: readonly [number, number, number]) => number;

/** Parameters shared by the sums; `footprint` is tg_footprint(p) (0: no filtering needed). */
export interface FractalParams {
  readonly octaves: number;
  readonly lacunarity: number;
  readonly period?: readonly [number, number, number];
  readonly filtered?: boolean;
  readonly footprint?: number;
  /** dFdx(p) and dFdy(p), where the 2x2 grid samples; zeros when absent. */
  readonly pixel?: { readonly dx: readonly number[]; readonly dy: readonly number[] };
  /** The basis's filter (basis_*_filter): the share kept at a footprint and the onsets, [signed, absolute]; shares 1 and onsets 1 when absent. */
  readonly filter?: {
    readonly share: (footprint: number) => readonly [number, number];
    readonly onset: readonly [number, number];
  };
  /** The basis's [mean, mean |n|, mean n^2] that filtered octaves fade to; zeros when absent. */
  readonly stats?: readonly [number, number, number];
  /**
   * Round the octave frequency, amplitude and scaled point to float32 as the shader does
   * (f *= lacunarity in float), so a comparison with the GPU measures the sums and the
   * noise rather than that rounding.
   */
  readonly float32?: boolean;
}

/** Largest number of octaves any sum evaluates (a GPU cannot hang on a shared graph). */
export const MAX_OCTAVES = 16;

/** How octave i is evaluated: [the fractional-octave blend, grid samples per axis (0 to 3), one sample's footprint]. */
export function octavePlan(
  octaves: number,
  i: number,
  footprint: number,
  onset: number,
): [count: number, grid: number, sampleFootprint: number] {
  const count = Math.min(Math.max(octaves - i, 0), 1);
  const x = footprint / onset;
  const n = x <= 1 ? 1 : x <= 2 ? 2 : x < 8 && footprint < 8 ? 3 : 0;
  return [count, n, footprint / Math.max(n, 1)];
}

/** The points of an n x n grid over the pixel around p (p itself for n = 1). */
function gridPoints(p: readonly number[], n: number, params: FractalParams): number[][] {
  const dx = params.pixel?.dx ?? [0, 0, 0];
  const dy = params.pixel?.dy ?? [0, 0, 0];
  const out: number[][] = [];
  for (let a = 0; a < n; a++) {
    for (let b = 0; b < n; b++) {
      const ox = (a + 0.5) / n - 0.5;
      const oy = (b + 0.5) / n - 0.5;
      out.push(p.map((v, k) => v + ox * dx[k] + oy * dy[k]));
    }
  }
  return out;
}

const mix = (a: number, b: number, t: number) => a * (1 - t) + b * t;

/** tg_fractal_octave_shift's constants. */
const SHIFT = [0.7548777, 0.5698403, 0.4301597, 0.3250296];

function octaveArgs(
  p: readonly number[],
  w: number,
  f: number,
  i: number,
  period: readonly number[],
  float32: boolean,
) {
  const r = float32 ? Math.fround : (x: number) => x;
  const shift = SHIFT.map((c) => {
    const t = r(r(c) * (i + 1));
    return t - Math.floor(t);
  });
  const q: [number, number, number, number] = [
    r(r(p[0] * f) + shift[0]),
    r(r(p[1] * f) + shift[1]),
    r(r(p[2] * f) + shift[2]),
    r(r(w * f) + shift[3]),
  ];
  const per: [number, number, number] = [r(period[0] * f), r(period[1] * f), r(period[2] * f)];
  return { q, per };
}

function sum(basis: Basis, p: readonly number[], w: number, gain: number, params: FractalParams, abs: boolean): number {
  const period = params.period ?? [256, 256, 256];
  const r = params.float32 ? Math.fround : (x: number) => x;
  const mean = (params.stats ?? [0, 0, 0])[abs ? 1 : 0];
  const footprint = params.filtered ? (params.footprint ?? 0) : 0;
  const onset = params.filter?.onset[abs ? 1 : 0] ?? 1;
  let total = 0;
  let f = 1;
  let amp = 1;
  for (let i = 0; i < MAX_OCTAVES; i++) {
    const [count, samples, x] = octavePlan(params.octaves, i, footprint * f, onset);
    if (count <= 0) break;
    let n = mean;
    if (samples > 0) {
      const values = gridPoints(p, samples, params).map((at) => {
        const { q, per } = octaveArgs(at, w, f, i, period, params.float32 ?? false);
        const v = basis(q, per);
        return abs ? Math.abs(v) : v;
      });
      n = values.reduce((a, b) => a + b, 0) / values.length;
    }
    if (x > 0) n = mix(mean, n, params.filter?.share(x)[abs ? 1 : 0] ?? 1);
    total += count * amp * n;
    f = r(f * params.lacunarity);
    amp = r(amp * gain);
  }
  return total;
}

/** Fractional Brownian motion: sum of gain^i noise(lacunarity^i (p, w)). */
export function fbm(basis: Basis, p: readonly number[], w: number, gain: number, params: FractalParams): number {
  return sum(basis, p, w, gain, params, false);
}

/** Perlin's turbulence: sum of gain^i |noise(lacunarity^i (p, w))|. */
export function turbulence(basis: Basis, p: readonly number[], w: number, gain: number, params: FractalParams): number {
  return sum(basis, p, w, gain, params, true);
}

/** Musgrave's ridged multifractal. */
export function ridged(
  basis: Basis,
  p: readonly number[],
  w: number,
  H: number,
  offset: number,
  gain: number,
  params: FractalParams,
): number {
  const period = params.period ?? [256, 256, 256];
  const r = params.float32 ? Math.fround : (x: number) => x;
  const [, meanAbs, meanSq] = params.stats ?? [0, 0, 0];
  const spread = Math.sqrt(Math.max(meanSq - meanAbs * meanAbs, 0));
  const low = (offset - meanAbs - spread) ** 2;
  const high = (offset - meanAbs + spread) ** 2;
  const middle = offset * offset - 2 * offset * meanAbs + meanSq;
  const footprint = params.filtered ? (params.footprint ?? 0) : 0;
  const onset = params.filter?.onset[1] ?? 1;
  // Eight weight chains: chain j draws `high` at octave i where bit (i mod 3) of j is set.
  let weights = new Array<number>(8).fill(1);
  let total = 0;
  let f = 1;
  for (let i = 0; i < MAX_OCTAVES; i++) {
    const [count, grid, x] = octavePlan(params.octaves, i, footprint * f, onset);
    if (count <= 0) break;
    const keep = grid === 0 ? 0 : x > 0 ? (params.filter?.share(x)[1] ?? 1) : 1;
    const signals =
      grid === 0
        ? [null]
        : gridPoints(p, grid, params).map((at) => {
            const { q, per } = octaveArgs(at, w, f, i, period, params.float32 ?? false);
            return (offset - Math.abs(basis(q, per))) ** 2;
          });
    let octave = 0;
    const next = new Array<number>(8).fill(0);
    for (let j = 0; j < 8; j++) {
      const drawn = (j >> (i % 3)) & 1 ? high : low;
      for (const signal of signals) {
        // A sample's signal at its point weights the next octave; its part of the pixel's average goes in the sum.
        const point = signal ?? drawn;
        const part = signal === null ? drawn : keep < 1 ? mix(middle, signal, keep) : signal;
        octave += (part * weights[j]) / (8 * signals.length);
        next[j] += Math.min(Math.max(point * weights[j] * gain, 0), 1) / signals.length;
      }
    }
    weights = next;
    total += count * octave * Math.pow(f, -H);
    f = r(f * params.lacunarity);
  }
  return total;
}
