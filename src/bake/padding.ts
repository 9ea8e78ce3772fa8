/**
 * Padding of a baked atlas: texels outside every triangle take the value of the nearest
 * covered texel, so mipmaps and bilinear filtering at a seam read the island's colours
 * instead of the background. A breadth-first search from every covered texel at once
 * (8-connected, so the distance is the chessboard distance) finds each empty texel's
 * source in one pass over the image; the sources are computed once per bake and applied
 * to every map.
 */

/** The default padding: 16 texels at 2048², scaled with the atlas size (at least 1). */
export function defaultPadding(size: number): number {
  return Math.max(1, Math.round((16 * size) / 2048));
}

/**
 * For each texel of a width x height image (row-major), the index of the texel whose value
 * it takes: itself when `covered` (non-zero), else the nearest covered texel at most
 * `radius` texels away (Infinity: every empty texel, up to the next island), else -1.
 */
export function paddingSources(covered: Uint8Array, width: number, height: number, radius: number): Int32Array {
  const n = width * height;
  if (covered.length !== n) throw new RangeError(`coverage has ${covered.length} texels, expected ${width}x${height}`);
  const source = new Int32Array(n).fill(-1);
  const queue = new Int32Array(n);
  let tail = 0;
  for (let i = 0; i < n; i++) if (covered[i]) source[i] = i;
  // The search starts from the covered texels next to an empty one (4 neighbours): the
  // others' neighbours are all covered, so seeding only the border visits the same texels.
  for (let i = 0; i < n; i++) {
    if (!covered[i]) continue;
    const x = i % width;
    if (
      (x > 0 && !covered[i - 1]) ||
      (x < width - 1 && !covered[i + 1]) ||
      (i >= width && !covered[i - width]) ||
      (i + width < n && !covered[i + width])
    )
      queue[tail++] = i;
  }
  // Ring by ring: the texels reached in ring r are queue[ringStart, ringEnd). Each ring steps
  // to the 4 neighbours first and to the diagonals after, so a straight edge extends
  // straight out instead of in diagonal streaks.
  const steps = [
    [1, 0],
    [-1, 0],
    [0, 1],
    [0, -1],
    [1, 1],
    [-1, 1],
    [1, -1],
    [-1, -1],
  ];
  let head = 0;
  for (let ring = 1; ring <= radius && head < tail; ring++) {
    const ringStart = head;
    const ringEnd = tail;
    for (let pass = 0; pass < 2; pass++) {
      for (let q = ringStart; q < ringEnd; q++) {
        const i = queue[q];
        const x = i % width;
        const y = (i - x) / width;
        const s = source[i];
        for (let k = pass * 4; k < pass * 4 + 4; k++) {
          const xx = x + steps[k][0];
          const yy = y + steps[k][1];
          if (xx < 0 || xx >= width || yy < 0 || yy >= height) continue;
          const j = yy * width + xx;
          if (source[j] !== -1) continue;
          source[j] = s;
          queue[tail++] = j;
        }
      }
    }
    head = ringEnd;
  }
  return source;
}

/** What padding does to every map of one atlas: the texels to copy and the ones left empty (from paddingSources). */
export interface PaddingPlan {
  /** Pairs [texel, source, texel, source, ...] of the padded texels. */
  readonly copies: Int32Array;
  /** Texels beyond the padding (filled with the mean by applyPadding). */
  readonly empty: Int32Array;
  /** Every `stride`-th covered texel, whose mean the empty texels get. */
  readonly samples: Int32Array;
}

/** The plan of `sources` (paddingSources), computed once and applied to every map. */
export function paddingPlan(sources: Int32Array): PaddingPlan {
  let copied = 0,
    empties = 0,
    covered = 0;
  for (let i = 0; i < sources.length; i++) {
    const s = sources[i];
    if (s === i) covered++;
    else if (s >= 0) copied++;
    else empties++;
  }
  // The empty texels' mean from at most about 64k covered texels: a background, not a measurement.
  const stride = Math.max(1, Math.floor(covered / 65536));
  const copies = new Int32Array(copied * 2);
  const empty = new Int32Array(empties);
  const samples = new Int32Array(Math.ceil(covered / stride));
  for (let i = 0, c = 0, e = 0, k = 0, n = 0; i < sources.length; i++) {
    const s = sources[i];
    if (s === i) {
      if (n++ % stride === 0) samples[k++] = i;
    } else if (s >= 0) {
      copies[c++] = i;
      copies[c++] = s;
    } else empty[e++] = i;
  }
  return { copies, empty, samples };
}

/**
 * Applies a plan in place (`channels` floats per texel): each padded texel gets its source's
 * value; the texels beyond the padding get the mean of the covered texels: the smallest
 * mipmaps average towards it anyway, and an opaque material's alpha stays 1 there (an empty
 * texel of alpha 0 would make the whole map translucent).
 */
export function applyPadding(image: Float32Array, plan: PaddingPlan, channels = 4): void {
  const { copies, empty, samples } = plan;
  for (let k = 0; k < copies.length; k += 2) {
    const d = copies[k] * channels;
    const o = copies[k + 1] * channels;
    for (let c = 0; c < channels; c++) image[d + c] = image[o + c];
  }
  if (!empty.length || !samples.length) return;
  const mean = new Float64Array(channels);
  for (let k = 0; k < samples.length; k++)
    for (let c = 0; c < channels; c++) mean[c] += image[samples[k] * channels + c];
  for (let c = 0; c < channels; c++) mean[c] /= samples.length;
  for (let k = 0; k < empty.length; k++) for (let c = 0; c < channels; c++) image[empty[k] * channels + c] = mean[c];
}
