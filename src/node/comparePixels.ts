/**
 * Golden-image comparison on raw pixels (docs/architecture.md, "Golden images"): a pixel fails when any channel
 * differs by more than `channelTolerance` (2/255 by default), an image when more than
 * `maxFailFraction` (0.1%) of its pixels fail.
 */

/** Tolerances; the defaults are the same-renderer ones. Cross-renderer checks use 4 and 0.005. */
export interface CompareOptions {
  readonly channelTolerance?: number;
  readonly maxFailFraction?: number;
}

/** The verdict and a diff image (failing pixels red over a dimmed copy of the expected image). */
export interface Comparison {
  readonly pass: boolean;
  readonly failedPixels: number;
  readonly totalPixels: number;
  readonly maxChannelDiff: number;
  readonly diff: Uint8Array;
}

/** Compares two RGBA8 images of the same size. */
export function comparePixels(
  actual: Uint8Array,
  expected: Uint8Array,
  width: number,
  height: number,
  options: CompareOptions = {},
): Comparison {
  const tolerance = options.channelTolerance ?? 2;
  const maxFail = options.maxFailFraction ?? 0.001;
  const total = width * height;
  if (actual.length !== total * 4 || expected.length !== total * 4)
    throw new RangeError(`comparePixels: both images must be ${width}x${height} RGBA8`);
  const diff = new Uint8Array(total * 4);
  let failed = 0;
  let worst = 0;
  for (let p = 0; p < total; p++) {
    const i = p * 4;
    let d = 0;
    for (let c = 0; c < 4; c++) d = Math.max(d, Math.abs(actual[i + c] - expected[i + c]));
    worst = Math.max(worst, d);
    if (d > tolerance) {
      failed++;
      diff.set([255, 0, 0, 255], i);
    } else {
      const grey = Math.round((expected[i] + expected[i + 1] + expected[i + 2]) / 12);
      diff.set([grey, grey, grey, 255], i);
    }
  }
  return { pass: failed <= total * maxFail, failedPixels: failed, totalPixels: total, maxChannelDiff: worst, diff };
}
