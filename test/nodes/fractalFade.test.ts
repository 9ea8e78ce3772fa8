// Filtered fractal sums fade the octaves the pixel footprint drops to the octave's mean
// (basis_*_stats), not to 0: a minified or far-away area keeps the sum's average. The
// average of a filtered render (Mesa, where fwidth gives the footprint) is compared with
// the average of the unfiltered sum at random points of the same region, read back as
// 32-bit floats through sampleGraph (points have no footprint, so nothing is filtered).
// The stats functions themselves are checked against the basis, sampled on Mesa.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { GraphDocument, ParamValue } from '../../src/graph/types';
import { render } from '../../src/node/render';
import { sampleGraph } from '../../src/node/sample';
import { closeSharedDevice } from '../../src/node/sharedDevice';
import { basisSetting } from '../../src/nodes/fractal/basisSetting';
import { requireMesa } from '../support/requireTools';
import { evaluate } from './libraryGpuEval';

beforeAll(() => {
  requireMesa();
});
afterAll(() => closeSharedDevice());

function lcg(seed: number): () => number {
  let s = seed >>> 0;
  return () => (s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 2 ** 32;
}

/**
 * The sum `type` at p = (pos.xy * scale, 0.37) (z off the lattice planes, where Perlin
 * noise has other statistics), times `k` plus `c` so the image holds it in [0, 1].
 */
function sumGraph(type: string, basis: string, filtered: boolean, scale: number, k: number, c: number): GraphDocument {
  const params: Record<string, ParamValue> = { octaves: 6, filtered };
  return {
    format: 'texgraph/1',
    nodes: [
      { id: 'pos', type: 'input/position', position: [0, 0], params: {} },
      { id: 'm', type: 'math/multiply', position: [100, 0], params: {} },
      { id: 's', type: 'input/vector', position: [0, 100], params: { value: [scale, scale, 0] } },
      { id: 'z', type: 'input/vector', position: [0, 200], params: { value: [0, 0, 0.37] } },
      { id: 'a', type: 'math/add', position: [200, 0], params: {} },
      { id: 'f', type, position: [300, 0], params, settings: { basis } },
      { id: 'k', type: 'math/multiply', position: [400, 0], params: { b: k } },
      { id: 'h', type: 'math/add', position: [500, 0], params: { b: c } },
    ],
    edges: [
      { id: 'e0', from: { node: 'pos', port: 'out' }, to: { node: 'm', port: 'a' } },
      { id: 'e1', from: { node: 's', port: 'out' }, to: { node: 'm', port: 'b' } },
      { id: 'e2', from: { node: 'm', port: 'out' }, to: { node: 'a', port: 'a' } },
      { id: 'e3', from: { node: 'z', port: 'out' }, to: { node: 'a', port: 'b' } },
      { id: 'e4', from: { node: 'a', port: 'out' }, to: { node: 'f', port: 'p' } },
      { id: 'e5', from: { node: 'f', port: 'out' }, to: { node: 'k', port: 'a' } },
      { id: 'e6', from: { node: 'k', port: 'out' }, to: { node: 'h', port: 'a' } },
    ],
    groups: {},
  };
}

const target = { kind: 'node' as const, node: 'h' };

/** Mean red value of a filtered render of the slice [0, 1]^2, in the graph's units. */
async function filteredMean(doc: GraphDocument, size: number): Promise<number> {
  const img = await render(doc, { width: size, height: size, target });
  let sum = 0;
  for (let i = 0; i < img.data.length; i += 4) sum += img.data[i] / 255;
  return sum / (size * size);
}

/** Mean of the unfiltered graph at random points of the same slice. */
async function unfilteredMean(doc: GraphDocument, n: number): Promise<number> {
  const rnd = lcg(7);
  const points = Array.from({ length: n }, () => [rnd(), rnd(), 0]);
  const values = await sampleGraph(doc, points, { target });
  return values.reduce((s: number, v) => s + (typeof v === 'number' ? v : v[0]), 0) / n;
}

// [type, basis, k, c, tolerance]: k and c fit the sum's range into [0, 1] without
// clipping its bulk. The tolerance is in image units: 0.012 is about 3/255, while fading
// to 0 misses turbulence's mean by about 0.2. Ridged carries eight weight chains through
// the dropped octaves (a single chain of mean signals landed about 8% above the mean).
const SUMS: [string, string, number, number, number][] = [
  ['fractal/turbulence', 'perlin3', 0.5, 0, 0.012],
  ['fractal/turbulence', 'simplex3', 0.4, 0, 0.012],
  ['fractal/fbm', 'perlin3', 0.25, 0.5, 0.012],
  ['fractal/fbm', 'cellular_f1', 0.25, 0, 0.012],
  ['fractal/ridged', 'perlin3', 0.4, 0, 0.012],
  ['fractal/ridged', 'simplex3', 0.4, 0, 0.012],
];

describe('filtered fractal sums keep their average where octaves are dropped', () => {
  // 64 px over 400 cells: a footprint of about 9 cells, every octave dropped; 128 px over
  // 24 cells: the first octave kept, the finer ones faded.
  it.each(SUMS)(
    '%s (%s): filtered far away and minified, the same mean as unfiltered',
    async (type, basis, k, c, tolerance) => {
      for (const [scale, size] of [
        [400, 64],
        [24, 128],
      ]) {
        const reference = await unfilteredMean(sumGraph(type, basis, false, scale, k, c), 8192);
        const filtered = await filteredMean(sumGraph(type, basis, true, scale, k, c), size);
        expect(
          Math.abs(filtered - reference),
          `${type} ${basis} at ${scale} cells: filtered ${filtered}, unfiltered ${reference}`,
        ).toBeLessThan(tolerance);
      }
    },
  );
});

describe('basis statistics', () => {
  const rnd = lcg(99);
  const samples = Array.from({ length: 32768 }, () => ({
    a: [rnd() * 1000 - 500, rnd() * 1000 - 500, rnd() * 1000 - 500],
    b: [rnd() * 1000 - 500, 0, 0],
  }));

  it.each(basisSetting.options.map((o) => [o.value, o.bind.basis_noise, o.bind.basis_stats] as const))(
    '%s: %s_stats() holds its mean, mean |n| and mean n^2',
    (_value, noise, stats) => {
      const paths = [`fractal/${noise}`, `fractal/${stats}`];
      const measured = evaluate(
        paths,
        `float n = ${noise}(vec4(tg_position, tg_normal.x), vec3(4.0)); tg_fragColor = vec4(n, abs(n), n * n, 1.0);`,
        samples,
      );
      const mean = [0, 1, 2].map((c) => measured.reduce((s, v) => s + v[c], 0) / samples.length);
      const [stated] = evaluate(paths, `tg_fragColor = vec4(${stats}(), 1.0);`, [{}]);
      // Sampling error at 32,768 points is below 0.003; the periodic basis measures a little low at period 4.
      for (let c = 0; c < 3; c++) expect(Math.abs(stated[c] - mean[c]), `${noise} component ${c}`).toBeLessThan(0.01);
    },
  );
});
