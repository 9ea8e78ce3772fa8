// How close filtered fractal sums come to the 8x8 supersampled truth, per sum, basis and
// scale (test/support/fractalFidelity.ts: 12 octaves at 16, 64 and 256 first-octave
// cycles across a 256-pixel image, a 64-pixel part of it, grey = (sum - its mean) *
// 0.35 + 0.5): RMSE of the filtered and the unfiltered render against the truth, in
// thousandths of full scale. Target: filtered at most 20 and below unfiltered. Then a
// slow zoom-out (8 frames, 2% each, from 128 cycles across): the mean change of a pixel
// from frame to frame, filtered and unfiltered against the supersampled animation's.
// Last, what filtering costs: a 256x256 render of each sum, filtered and unfiltered
// (median of 5 after one warm-up, graph and GL compile included), and the unfiltered
// renders' times themselves (the sums' one-sample paths).
import { render } from '../src/node/render';
import { closeSharedDevice } from '../src/node/sharedDevice';
import { BASES, fidelity, fidelityGraph, shimmer, type SumType } from '../test/support/fractalFidelity';
import { median, type Bench, type Figure } from './bench';

/** Median ms of a 256x256 render of `type` over `basis` at `cycles` across. */
async function renderMs(type: SumType, basis: string, cycles: number, filtered: boolean): Promise<number> {
  const doc = fidelityGraph(type, basis, cycles, filtered);
  const times: number[] = [];
  for (let i = 0; i < 6; i++) {
    const start = performance.now();
    await render(doc, { width: 256, height: 256, target: { kind: 'node', node: 'grey' } });
    if (i > 0) times.push(performance.now() - start);
  }
  return median(times);
}

const SIZE = 64;
const SUMS: readonly SumType[] = ['fractal/fbm', 'fractal/turbulence', 'fractal/ridged'];

const bench: Bench = {
  name: 'fractal filter',
  async run() {
    const figures: Figure[] = [];
    for (const type of SUMS) {
      for (const basis of BASES) {
        for (const cycles of [16, 64, 256]) {
          const f = await fidelity(type, basis, cycles, SIZE);
          const label = `${type.slice(8)} ${basis} ${cycles} cycles`;
          const met = f.filtered <= 0.02 && f.filtered < f.unfiltered ? 'meets target' : 'MISSES target';
          figures.push({
            label: `${label}: RMSE filtered`,
            value: f.filtered * 1000,
            unit: 'e-3',
            note: `${met}; std dev truth ${f.std.truth.toFixed(3)}, filtered ${f.std.filtered.toFixed(3)}`,
          });
          figures.push({
            label: `${label}: RMSE unfiltered`,
            value: f.unfiltered * 1000,
            unit: 'e-3',
            note: `std dev ${f.std.unfiltered.toFixed(3)}`,
          });
        }
      }
    }
    const s = await shimmer('fractal/fbm', 'perlin3', 128, SIZE, 8);
    figures.push({
      label: 'zoom-out shimmer: supersampled',
      value: s.truth * 1000,
      unit: 'e-3 per frame',
      note: 'fbm perlin3, mean |change| of a pixel between frames',
    });
    figures.push({
      label: 'zoom-out shimmer: filtered',
      value: s.filtered * 1000,
      unit: 'e-3 per frame',
      note: `${((s.filtered - s.truth) * 1000).toFixed(1)}e-3 from the supersampled`,
    });
    figures.push({
      label: 'zoom-out shimmer: unfiltered',
      value: s.unfiltered * 1000,
      unit: 'e-3 per frame',
      note: `${((s.unfiltered - s.truth) * 1000).toFixed(1)}e-3 from the supersampled`,
    });
    for (const type of SUMS) {
      for (const basis of ['perlin3', 'cellular_f1']) {
        for (const cycles of [16, 64, 256]) {
          const filtered = await renderMs(type, basis, cycles, true);
          const unfiltered = await renderMs(type, basis, cycles, false);
          figures.push({
            label: `render time filtered / unfiltered: ${type.slice(8)} ${basis} ${cycles} cycles`,
            value: filtered / unfiltered,
            unit: 'x',
            note: `${filtered.toFixed(0)} ms / ${unfiltered.toFixed(0)} ms, 256x256`,
          });
        }
      }
    }
    closeSharedDevice();
    return figures;
  },
};
export default bench;
