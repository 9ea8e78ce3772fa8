// The noise and fractal GLSL itself, run through the compiler and the Mesa renderer
// (sampleGraph: one fragment per point, read back as 32-bit floats), against the
// TypeScript ports of the references (test/reference) at thousands of points, plus
// statistics of every noise: range, mean, isotropy (axis against diagonal variograms)
// and no correlation between lattice-shifted copies.
import { afterAll, describe, expect, it } from 'vitest';
import { sampleGraph } from '../../src/node/sample';
import { closeSharedDevice } from '../../src/node/sharedDevice';
import type { Edge, GraphDocument, NodeInstance, ParamValue } from '../../src/graph/types';
import { improvedNoise, improvedNoisePeriodic } from '../reference/improvedNoise';
import { noise2, noise4 } from '../reference/noise1234';
import { F2, F3, F4, G2, G3, G4, simplex2, simplex3, simplex4 } from '../reference/simplexNoise';
import { valueNoise3 } from '../reference/valueNoise';
import { cellular3 } from '../reference/cellularNoise';
import { fbm, ridged, turbulence, type Basis } from '../reference/fractal';

afterAll(() => closeSharedDevice());

type Vec3 = readonly [number, number, number];

function lcg(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (Math.imul(s, 1664525) + 1013904223) >>> 0;
    return s / 2 ** 32;
  };
}

/**
 * n points with coordinates in [-r, r] on a 2^-12 grid (exactly representable, and
 * x - y is exact too, which the 4D graphs use as w).
 */
function points(n: number, r: number, seed: number): Vec3[] {
  const rnd = lcg(seed);
  const c = () => Math.round((rnd() * 2 - 1) * r * 4096) / 4096;
  return Array.from({ length: n }, () => [c(), c(), c()] as const);
}

interface NodeUnderTest {
  readonly type: string;
  readonly params?: Record<string, ParamValue>;
  readonly settings?: Record<string, string>;
  /** Wire position.x - position.y into input w (4D noises). */
  readonly w?: boolean;
  /** Which input receives the position. */
  readonly input?: string;
}

/** input/position -> node (-> w = x - y), targeting the node's `port`. */
function graphOf(node: NodeUnderTest): GraphDocument {
  const nodes: NodeInstance[] = [
    { id: 'pos', type: 'input/position', position: [0, 0], params: {} },
    {
      id: 'n',
      type: node.type,
      position: [300, 0],
      params: node.params ?? {},
      ...(node.settings ? { settings: node.settings } : {}),
    },
  ];
  const edges: Edge[] = [{ id: 'e0', from: { node: 'pos', port: 'out' }, to: { node: 'n', port: node.input ?? 'p' } }];
  if (node.w) {
    nodes.push({ id: 'w', type: 'math/subtract', position: [150, 100], params: {} });
    edges.push({ id: 'e1', from: { node: 'pos', port: 'x' }, to: { node: 'w', port: 'a' } });
    edges.push({ id: 'e2', from: { node: 'pos', port: 'y' }, to: { node: 'w', port: 'b' } });
    edges.push({ id: 'e3', from: { node: 'w', port: 'out' }, to: { node: 'n', port: 'w' } });
  }
  return { format: 'texgraph/1', nodes, edges, groups: {} };
}

async function sample(node: NodeUnderTest, pts: readonly Vec3[], port?: string): Promise<number[]> {
  const values = await sampleGraph(graphOf(node), pts, {
    target: { kind: 'node', node: 'n', ...(port ? { port } : {}) },
  });
  return values.map((v) => {
    if (typeof v !== 'number') throw new Error(`expected a float output, got ${JSON.stringify(v)}`);
    return v;
  });
}

/** Largest |GLSL - reference| over the points the filter keeps, and how many it kept. */
function compare(
  pts: readonly Vec3[],
  got: readonly number[],
  ref: (p: Vec3) => number,
  keep: (p: Vec3) => boolean = () => true,
) {
  let worst = 0;
  let where: Vec3 = [0, 0, 0];
  let kept = 0;
  pts.forEach((p, i) => {
    if (!keep(p)) return;
    kept++;
    const e = Math.abs(got[i] - ref(p));
    if (!(e <= worst)) {
      worst = e;
      where = p;
    }
  });
  return { worst, where, kept };
}

// Simplex boundaries (cell faces in skewed space, and ties in the ordering of the
// offsets that pick the simplex), where float and double may choose different simplices.
const EPS = 1e-4;
const nearInteger = (v: number) => Math.abs(v - Math.round(v)) < EPS;
function awayFromSimplexBoundaries(c: readonly number[], F: number, G: number): boolean {
  const s = c.reduce((a, b) => a + b, 0) * F;
  const skewed = c.map((v) => v + s);
  if (skewed.some(nearInteger)) return false;
  const cell = skewed.map(Math.floor);
  const t = cell.reduce((a, b) => a + b, 0) * G;
  const x0 = c.map((v, k) => v - (cell[k] - t));
  for (let a = 0; a < x0.length; a++)
    for (let b = a + 1; b < x0.length; b++) if (Math.abs(x0[a] - x0[b]) < EPS) return false;
  return true;
}

const TOL = 1e-5;
const N = 6000;

describe('noise GLSL against the reference ports', () => {
  const pts = points(N, 256, 1);

  it('perlin3 equals ImprovedNoise.java for |coordinates| <= 256', async () => {
    const r = compare(pts, await sample({ type: 'noise/perlin3' }, pts), (p) => improvedNoise(p[0], p[1], p[2]));
    expect(r.worst, `at ${r.where}`).toBeLessThan(TOL);
  });

  it('perlin2 equals noise1234 noise2', async () => {
    const r = compare(pts, await sample({ type: 'noise/perlin2' }, pts), (p) => noise2(p[0], p[1]));
    expect(r.worst, `at ${r.where}`).toBeLessThan(TOL);
  });

  it('perlin4 equals noise1234 noise4 (w = x - y)', async () => {
    const r = compare(pts, await sample({ type: 'noise/perlin4', w: true }, pts), (p) =>
      noise4(p[0], p[1], p[2], p[0] - p[1]),
    );
    expect(r.worst, `at ${r.where}`).toBeLessThan(TOL);
  });

  it('perlin3_periodic equals the wrapped-lattice reference and repeats with its period', async () => {
    const period = [3, 5, 8] as const;
    const node = { type: 'noise/perlin3_periodic', params: { period: [...period] } };
    const small = points(N, 40, 2);
    const got = await sample(node, small);
    const r = compare(small, got, (p) => improvedNoisePeriodic(p[0], p[1], p[2], ...period));
    expect(r.worst, `at ${r.where}`).toBeLessThan(TOL);
    const shifted = small.map(
      (p, i) => [p[0] + period[0] * ((i % 5) - 2), p[1] - period[1] * (i % 3), p[2] + period[2] * (i % 4)] as const,
    );
    const again = await sample(node, shifted);
    again.forEach((v, i) => expect(Math.abs(v - got[i])).toBeLessThan(TOL));
    const plain = await sample({ type: 'noise/perlin3_periodic', params: { period: [256, 256, 256] } }, pts);
    expect(compare(pts, plain, (p) => improvedNoise(p[0], p[1], p[2])).worst).toBeLessThan(TOL);
  });

  it('simplex2 equals SimplexNoise.java away from simplex boundaries', async () => {
    const r = compare(
      pts,
      await sample({ type: 'noise/simplex2' }, pts),
      (p) => simplex2(p[0], p[1]),
      (p) => awayFromSimplexBoundaries([p[0], p[1]], F2, G2),
    );
    expect(r.kept).toBeGreaterThan(N * 0.99);
    expect(r.worst, `at ${r.where}`).toBeLessThan(TOL);
  });

  it('simplex3 equals SimplexNoise.java away from simplex boundaries', async () => {
    const r = compare(
      pts,
      await sample({ type: 'noise/simplex3' }, pts),
      (p) => simplex3(p[0], p[1], p[2]),
      (p) => awayFromSimplexBoundaries(p, F3, G3),
    );
    expect(r.kept).toBeGreaterThan(N * 0.99);
    expect(r.worst, `at ${r.where}`).toBeLessThan(TOL);
  });

  it('simplex4 equals SimplexNoise.java away from simplex boundaries (w = x - y)', async () => {
    const q = (p: Vec3) => [p[0], p[1], p[2], p[0] - p[1]];
    const r = compare(
      pts,
      await sample({ type: 'noise/simplex4', w: true }, pts),
      (p) => simplex4(p[0], p[1], p[2], p[0] - p[1]),
      (p) => awayFromSimplexBoundaries(q(p), F4, G4),
    );
    expect(r.kept).toBeGreaterThan(N * 0.99);
    expect(r.worst, `at ${r.where}`).toBeLessThan(TOL);
  });

  it('value3 equals the value-noise reference', async () => {
    const r = compare(pts, await sample({ type: 'noise/value3' }, pts), (p) => valueNoise3(p[0], p[1], p[2]));
    expect(r.worst, `at ${r.where}`).toBeLessThan(TOL);
  });

  it('cellular3 f1, f2 and f2 - f1 equal the reference for several jitters', async () => {
    for (const jitter of [1, 0.5, 0]) {
      const node = { type: 'noise/cellular3', params: { jitter } };
      for (const [k, port] of ['f1', 'f2', 'f2_minus_f1'].entries()) {
        const r = compare(pts, await sample(node, pts, port), (p) => cellular3(p[0], p[1], p[2], jitter)[k]);
        expect(r.worst, `jitter ${jitter} ${port} at ${r.where}`).toBeLessThan(TOL);
      }
    }
  });

  it.each(['euclidean', 'manhattan', 'chebyshev'] as const)(
    'cellular3 with the %s distance equals the reference, its cell values too',
    async (metric) => {
      for (const jitter of [1, 0.6]) {
        const node = { type: 'noise/cellular3', params: { jitter }, settings: { distance: metric } };
        for (const [k, port] of ['f1', 'f2', 'f2_minus_f1'].entries()) {
          const r = compare(pts, await sample(node, pts, port), (p) => cellular3(p[0], p[1], p[2], jitter, metric)[k]);
          expect(r.worst, `${metric} jitter ${jitter} ${port} at ${r.where}`).toBeLessThan(TOL);
        }
        // which cell is nearest is a float32 against a float64 decision: points on a border are left out
        const clear = (p: Vec3) => cellular3(p[0], p[1], p[2], jitter, metric)[2] > 1e-3;
        const r = compare(
          pts,
          await sample(node, pts, 'cell_random'),
          (p) => cellular3(p[0], p[1], p[2], jitter, metric)[3],
          clear,
        );
        expect(r.kept).toBeGreaterThan(pts.length * 0.99);
        expect(r.worst, `${metric} jitter ${jitter} cell_random at ${r.where}`).toBe(0);
      }
    },
  );
});

describe('fractal GLSL against the reference ports', () => {
  const pts = points(3000, 6, 3);
  const bases: Record<string, { basis: Basis; keep?: (q: readonly number[]) => boolean }> = {
    perlin3: { basis: (q) => improvedNoise(q[0], q[1], q[2]) },
    perlin2: { basis: (q) => noise2(q[0], q[1]) },
    perlin4: { basis: (q) => noise4(q[0], q[1], q[2], q[3]) },
    perlin3_periodic: { basis: (q, per) => improvedNoisePeriodic(q[0], q[1], q[2], ...per) },
    simplex2: { basis: (q) => simplex2(q[0], q[1]), keep: (q) => awayFromSimplexBoundaries(q.slice(0, 2), F2, G2) },
    simplex3: {
      basis: (q) => simplex3(q[0], q[1], q[2]),
      keep: (q) => awayFromSimplexBoundaries(q.slice(0, 3), F3, G3),
    },
    simplex4: { basis: (q) => simplex4(q[0], q[1], q[2], q[3]), keep: (q) => awayFromSimplexBoundaries(q, F4, G4) },
    value3: { basis: (q) => valueNoise3(q[0], q[1], q[2]) },
    cellular_f1: { basis: (q) => cellular3(q[0], q[1], q[2], 1)[0] },
    cellular_f2: { basis: (q) => cellular3(q[0], q[1], q[2], 1)[1] },
    cellular_f2_minus_f1: { basis: (q) => cellular3(q[0], q[1], q[2], 1)[2] },
  };

  it.each(Object.keys(bases))('fbm, turbulence and ridged over %s equal the reference', async (name) => {
    const { basis, keep } = bases[name];
    for (const lacunarity of [2, 2.13]) {
      const params = { octaves: 5.5, lacunarity, period: [4, 4, 4] as [number, number, number], filtered: false };
      const node = (type: string, extra: Record<string, ParamValue>) => ({
        type,
        params: { ...params, period: [4, 4, 4], ...extra },
        settings: { basis: name },
        w: true,
      });
      const fb = await sample(node('fractal/fbm', { gain: 0.55 }), pts);
      const tu = await sample(node('fractal/turbulence', { gain: 0.5 }), pts);
      const ri = await sample(node('fractal/ridged', { H: 0.9, offset: 1, gain: 2 }), pts);
      const ref = { ...params, float32: true };
      // With a simplex basis, skip points where any octave's point lies near a simplex boundary.
      const probe: Basis = (q, per) => {
        if (keep && !keep(q)) ok = false;
        return basis(q, per);
      };
      let ok = true;
      const away = (p: Vec3) => {
        ok = true;
        fbm(probe, p, p[0] - p[1], 0.55, ref);
        return ok;
      };
      const cases: [string, number[], (p: Vec3) => number][] = [
        ['fbm', fb, (p) => fbm(basis, p, p[0] - p[1], 0.55, ref)],
        ['turbulence', tu, (p) => turbulence(basis, p, p[0] - p[1], 0.5, ref)],
        ['ridged', ri, (p) => ridged(basis, p, p[0] - p[1], 0.9, 1, 2, ref)],
      ];
      for (const [sum, got, f] of cases) {
        const r = compare(pts, got, f, away);
        expect(r.kept).toBeGreaterThan(pts.length * 0.9);
        // simplex4: four shifted coordinates rounded per octave, and its skew sums all four (one point reached 6.3e-5)
        expect(r.worst, `${sum} lacunarity ${lacunarity} at ${r.where}`).toBeLessThan(
          (name === 'simplex4' ? 8 : 4) * TOL,
        );
      }
    }
  });
});

// Statistics of the GLSL noises (every node, every output).
interface StatsCase {
  readonly label: string;
  readonly node: NodeUnderTest;
  readonly port?: string;
  /** The range the shader header promises. */
  readonly range: readonly [number, number];
  /** Expected mean (0 for the signed noises); undefined: not checked. */
  readonly mean?: number;
  /** 2D noises vary only in x and y. */
  readonly planar?: boolean;
}

const SIGNED = [-1, 1] as const;
const statsCases: StatsCase[] = [
  { label: 'perlin3', node: { type: 'noise/perlin3' }, range: SIGNED, mean: 0 },
  { label: 'perlin2', node: { type: 'noise/perlin2' }, range: SIGNED, mean: 0, planar: true },
  { label: 'perlin4 (w = 0.37)', node: { type: 'noise/perlin4', params: { w: 0.37 } }, range: SIGNED, mean: 0 },
  {
    label: 'perlin3_periodic (period 24)',
    node: { type: 'noise/perlin3_periodic', params: { period: [24, 24, 24] } },
    range: SIGNED,
    mean: 0,
  },
  { label: 'simplex3', node: { type: 'noise/simplex3' }, range: SIGNED, mean: 0 },
  { label: 'simplex2', node: { type: 'noise/simplex2' }, range: SIGNED, mean: 0, planar: true },
  { label: 'simplex4 (w = 0.37)', node: { type: 'noise/simplex4', params: { w: 0.37 } }, range: SIGNED, mean: 0 },
  { label: 'value3', node: { type: 'noise/value3' }, range: SIGNED, mean: 0 },
  { label: 'cellular3 f1', node: { type: 'noise/cellular3' }, port: 'f1', range: [0, 1.25] },
  { label: 'cellular3 f2', node: { type: 'noise/cellular3' }, port: 'f2', range: [0, 1.35] },
  { label: 'cellular3 f2_minus_f1', node: { type: 'noise/cellular3' }, port: 'f2_minus_f1', range: [0, 1.25] },
];

function meanAndSd(v: readonly number[]): { mean: number; sd: number } {
  const mean = v.reduce((a, b) => a + b, 0) / v.length;
  return { mean, sd: Math.sqrt(v.reduce((a, b) => a + (b - mean) ** 2, 0) / v.length) };
}

function correlation(a: readonly number[], b: readonly number[]): number {
  const A = meanAndSd(a);
  const B = meanAndSd(b);
  let c = 0;
  for (let i = 0; i < a.length; i++) c += (a[i] - A.mean) * (b[i] - B.mean);
  return c / a.length / (A.sd * B.sd);
}

const unit = (d: readonly number[]) => {
  const l = Math.hypot(...d);
  return d.map((x) => x / l);
};

describe('noise GLSL statistics', () => {
  it.each(statsCases.map((c) => [c.label, c] as const))(
    '%s: range, mean, isotropy, no lattice correlation',
    async (_label, c) => {
      const base = points(12000, 100, 11);
      const M = 4000;
      const start = points(M, 100, 12);
      const axes = c.planar
        ? [
            [1, 0, 0],
            [0, 1, 0],
          ]
        : [
            [1, 0, 0],
            [0, 1, 0],
            [0, 0, 1],
          ];
      const diagonals = c.planar
        ? [
            [1, 1, 0],
            [1, -1, 0],
            [2, 1, 0],
          ]
        : [
            [1, 1, 1],
            [1, -1, 1],
            [1, 1, 0],
            [0, 1, -1],
            [2, 1, 0],
          ];
      const dist = 0.35;
      const offsets = [...axes, ...diagonals].map((d) => unit(d).map((x) => x * dist));
      // Lattice shifts by whole cells beyond every kernel's reach (powers of two among them): a
      // hash with structure or a short period would correlate them.
      const shifts = (
        c.planar
          ? [
              [1, 0, 0],
              [0, 1, 0],
              [1, 1, 0],
            ]
          : [
              [1, 0, 0],
              [0, 1, 0],
              [0, 0, 1],
              [1, 1, 1],
            ]
      ).flatMap((d) => [4, 16, 37, 64].map((k) => d.map((x) => x * k)));
      const moved = [...offsets, ...shifts].flatMap((o) =>
        start.map((p) => [p[0] + o[0], p[1] + o[1], p[2] + o[2]] as const),
      );
      const all = await sample(c.node, [...base, ...start, ...moved], c.port);
      const values = all.slice(0, base.length);
      const at = all.slice(base.length, base.length + M);
      const block = (k: number) => all.slice(base.length + M * (k + 1), base.length + M * (k + 2));

      const lo = Math.min(...values);
      const hi = Math.max(...values);
      expect(lo).toBeGreaterThanOrEqual(c.range[0]);
      expect(hi).toBeLessThanOrEqual(c.range[1]);
      // The noise uses its range: no constant or collapsed output.
      expect(hi - lo).toBeGreaterThan(0.5 * (c.range[1] - c.range[0]));
      const { mean, sd } = meanAndSd(values);
      expect(sd).toBeGreaterThan(0.05);
      if (c.mean !== undefined) expect(Math.abs(mean - c.mean)).toBeLessThan(0.03);

      // Isotropy: mean squared difference over a step of `dist` along each axis and diagonal.
      const vario = offsets.map((_, k) => block(k).reduce((a, v, i) => a + (v - at[i]) ** 2, 0) / M);
      const ratio = Math.max(...vario) / Math.min(...vario);
      expect(ratio, `variograms ${vario.map((v) => v.toFixed(4)).join(' ')}`).toBeLessThan(1.25);

      for (let k = 0; k < shifts.length; k++) {
        const r = correlation(at, block(offsets.length + k));
        // Sampling error is about 0.016; Perlin's own table, looked up last along z without
        // further mixing, gives ImprovedNoise up to 0.072 there (z shifts by 4 and 64).
        expect(Math.abs(r), `shift ${shifts[k]}`).toBeLessThan(0.08);
      }
    },
  );
});

describe('fractal footprint filtering in a rendered image', () => {
  // A 128 x 128 slice of turbulence at 20 lattice cells across. On a slice the footprint
  // length(fwidth(p)) is sqrt(2) * 20 / 128 = 0.22 cells: octave 0 is one sample, the
  // finer ones grids of samples scaled by what the pixel keeps of them.
  const doc = (filtered: boolean, scale: number, octaves = 6): GraphDocument => ({
    format: 'texgraph/1',
    nodes: [
      { id: 'pos', type: 'input/position', position: [0, 0], params: {} },
      { id: 'k', type: 'math/multiply', position: [150, 0], params: { b: scale } },
      {
        id: 't',
        type: 'fractal/turbulence',
        position: [300, 0],
        params: { octaves, filtered },
        settings: { basis: 'perlin3' },
      },
      { id: 'h', type: 'math/multiply', position: [450, 0], params: { b: 0.5 } },
    ],
    edges: [
      { id: 'e0', from: { node: 'pos', port: 'out' }, to: { node: 'k', port: 'a' } },
      { id: 'e1', from: { node: 'k', port: 'out' }, to: { node: 't', port: 'p' } },
      { id: 'e2', from: { node: 't', port: 'out' }, to: { node: 'h', port: 'a' } },
    ],
    groups: {},
  });
  /** Mean absolute difference between horizontally adjacent pixels (red channel, 0..255). */
  const roughness = (img: { width: number; height: number; data: Uint8Array }) => {
    let s = 0;
    for (let y = 0; y < img.height; y++)
      for (let x = 0; x + 1 < img.width; x++)
        s += Math.abs(img.data[(y * img.width + x + 1) * 4] - img.data[(y * img.width + x) * 4]);
    return s / (img.height * (img.width - 1));
  };
  /** An image averaged over 8x8 blocks, as RGBA8 again. */
  const boxDown = (img: { width: number; height: number; data: Uint8Array }) => {
    const width = img.width / 8;
    const height = img.height / 8;
    const data = new Uint8Array(width * height * 4);
    for (let y = 0; y < height; y++) {
      for (let x = 0; x < width; x++) {
        let s = 0;
        for (let j = 0; j < 8; j++)
          for (let i = 0; i < 8; i++) s += img.data[((y * 8 + j) * img.width + x * 8 + i) * 4];
        data[(y * width + x) * 4] = Math.round(s / 64);
      }
    }
    return { width, height, data };
  };

  it('keeps the roughness of the 8x8 supersampled render, where unfiltered sampling adds aliasing, and leaves resolved octaves alone', async () => {
    const { render } = await import('../../src/node/render');
    const opts = { width: 128, height: 128, target: { kind: 'node' as const, node: 'h' } };
    const sharp = roughness(await render(doc(false, 20), opts));
    const soft = roughness(await render(doc(true, 20), opts));
    const truth = roughness(boxDown(await render(doc(false, 20), { ...opts, width: 1024, height: 1024 })));
    expect(
      Math.abs(soft - truth),
      `roughness: filtered ${soft}, unfiltered ${sharp}, supersampled ${truth}`,
    ).toBeLessThan(0.4 * Math.abs(sharp - truth));
    // At 1 cell across, 5 octaves: the finest (footprint 16 * 0.011 = 0.18 cells) keeps almost all of itself.
    const coarse = await render(doc(false, 1, 5), opts);
    const coarseFiltered = await render(doc(true, 1, 5), opts);
    let worst = 0;
    for (let i = 0; i < coarse.data.length; i++)
      worst = Math.max(worst, Math.abs(coarse.data[i] - coarseFiltered.data[i]));
    expect(worst).toBeLessThanOrEqual(2);
  });
});
