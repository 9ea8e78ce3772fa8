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
  for (let i = 0; i < n; i++)
    if (covered[i]) {
      source[i] = i;
      queue[tail++] = i;
    }
  // Ring by ring: the texels reached in ring r are queue[ringStart, ringEnd).
  let head = 0;
  for (let ring = 1; ring <= radius && head < tail; ring++) {
    const ringEnd = tail;
    for (; head < ringEnd; head++) {
      const i = queue[head];
      const x = i % width;
      const y = (i - x) / width;
      const s = source[i];
      for (let dy = -1; dy <= 1; dy++) {
        const yy = y + dy;
        if (yy < 0 || yy >= height) continue;
        for (let dx = -1; dx <= 1; dx++) {
          const xx = x + dx;
          if (xx < 0 || xx >= width) continue;
          const j = yy * width + xx;
          if (source[j] !== -1) continue;
          source[j] = s;
          queue[tail++] = j;
        }
      }
    }
  }
  return source;
}

/** Copies each padded texel's value from its source (paddingSources) in place; `channels` floats per texel. */
export function applyPadding(image: Float32Array, sources: Int32Array, channels = 4): void {
  for (let i = 0; i < sources.length; i++) {
    const s = sources[i];
    if (s === i || s < 0) continue;
    const d = i * channels;
    const o = s * channels;
    for (let c = 0; c < channels; c++) image[d + c] = image[o + c];
  }
}

/**
 * Gives the texels padding left empty (source -1) the mean of the covered texels, per
 * channel: the smallest mipmaps average towards it anyway, and an opaque material's alpha
 * stays 1 there (an empty texel of alpha 0 would make the whole map translucent).
 */
export function fillBackground(image: Float32Array, sources: Int32Array, channels = 4): void {
  const sum = new Float64Array(channels);
  let count = 0;
  for (let i = 0; i < sources.length; i++)
    if (sources[i] === i) {
      count++;
      for (let c = 0; c < channels; c++) sum[c] += image[i * channels + c];
    }
  if (!count) return;
  for (let i = 0; i < sources.length; i++)
    if (sources[i] < 0) for (let c = 0; c < channels; c++) image[i * channels + c] = sum[c] / count;
}
