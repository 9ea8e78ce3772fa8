// Filtered fractal sums come closer to the supersampled truth than unfiltered ones (the
// figures, per basis, are printed by `npm run bench -- fractal filter`). Rendered through
// src/node/render on Mesa: the graph, sizes and truth are test/support/fractalFidelity's
// (a 64-pixel part of a 256-pixel image; the truth that part at 512x512 averaged over
// 8x8 blocks, the 2048x2048 truth of the whole image). The filter tables the sums use
// are re-measured at a few footprints.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { closeSharedDevice } from '../../src/node/sharedDevice';
import { basisSetting } from '../../src/nodes/fractal/basisSetting';
import { requireMesa } from '../support/requireTools';
import { BASES, fidelity, shimmer, type SumType } from '../support/fractalFidelity';
import { measureFilterShare } from './basisFilterMeasure';
import { evaluate } from './libraryGpuEval';

beforeAll(() => {
  requireMesa();
});
afterAll(() => closeSharedDevice());

const SIZE = 64;
const CYCLES = [16, 64, 256];

const SUMS: readonly SumType[] = ['fractal/fbm', 'fractal/turbulence', 'fractal/ridged'];

describe('filtered fractal sums against the 8x8 supersampled truth', () => {
  it.each(SUMS.flatMap((type) => BASES.map((basis) => [type, basis] as const)))(
    '%s over %s: RMSE at most 0.02 and below unfiltered at 16, 64 and 256 cycles across',
    async (type, basis) => {
      for (const cycles of CYCLES) {
        const f = await fidelity(type, basis, cycles, SIZE);
        const what = `${type} ${basis} at ${cycles} cycles: RMSE filtered ${f.filtered.toFixed(5)}, unfiltered ${f.unfiltered.toFixed(5)}`;
        expect(f.filtered, what).toBeLessThanOrEqual(0.02);
        expect(f.filtered, what).toBeLessThan(f.unfiltered);
      }
    },
  );
});

describe('a slow zoom-out', () => {
  it("shimmers less filtered than unfiltered: mean frame-to-frame change nearer the supersampled animation's", async () => {
    // 8 frames, 2% further out each, from 128 cycles across (half a pixel per first-octave cell).
    const s = await shimmer('fractal/fbm', 'perlin3', 128, SIZE, 8);
    const what = `mean change per frame: truth ${s.truth.toFixed(4)}, filtered ${s.filtered.toFixed(4)}, unfiltered ${s.unfiltered.toFixed(4)}`;
    expect(s.filtered, what).toBeLessThan(s.unfiltered);
    expect(Math.abs(s.filtered - s.truth), what).toBeLessThan(0.5 * Math.abs(s.unfiltered - s.truth));
  });
});

describe('basis filter tables', () => {
  // Sampling error of a share at 2,048 boxes is about 0.02.
  it.each(basisSetting.options.map((o) => [o.value, o.bind.basis_filter] as const))(
    '%s: %s() holds the measured shares at 0.5, 1 and 2 cells',
    (basis, filter) => {
      for (const x of [0.5, 1, 2]) {
        const [stated] = evaluate([`fractal/${filter}`], `tg_fragColor = ${filter}(${x.toFixed(1)});`, [{}]);
        const measured = measureFilterShare(basis, x, 2048, 17);
        expect(Math.abs(stated[0] - measured[0]), `${basis} signed share at ${x}`).toBeLessThan(0.04);
        expect(Math.abs(stated[1] - measured[1]), `${basis} |n| share at ${x}`).toBeLessThan(0.04);
      }
    },
  );
});
