/**
 * Whole-image PNG encoding for texture maps: grey, RGB or RGBA, 8 or 16 bits per sample
 * (PNG spec 11.2.2), with an sRGB chunk on colour maps and none on data maps (a gAMA or
 * sRGB chunk on data would invite viewers to colour-convert it). Maps are held whole
 * anyway (they are rendered as floats), so this is one deflate, given by the caller:
 * Node's zlib headless, fflate in the browser.
 */

const SIGNATURE = Uint8Array.of(0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a);
const COLOR_TYPE: Readonly<Record<number, number>> = { 1: 0, 2: 4, 3: 2, 4: 6 };

const CRC_TABLE = (() => {
  const t = new Uint32Array(256);
  for (let n = 0; n < 256; n++) {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    t[n] = c >>> 0;
  }
  return t;
})();

/** CRC-32 of PNG chunks (ISO 3309). */
export function crc32(bytes: Uint8Array): number {
  let c = 0xffffffff;
  for (let i = 0; i < bytes.length; i++) c = CRC_TABLE[(c ^ bytes[i]) & 0xff] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

/** One PNG chunk: length, type, data, CRC. */
export function pngChunk(type: string, data: Uint8Array): Uint8Array {
  const out = new Uint8Array(12 + data.length);
  const view = new DataView(out.buffer);
  view.setUint32(0, data.length);
  for (let i = 0; i < 4; i++) out[4 + i] = type.charCodeAt(i);
  out.set(data, 8);
  view.setUint32(8 + data.length, crc32(out.subarray(4, 8 + data.length)));
  return out;
}

/** A PNG file of `chunks` (IHDR first, IEND last), after the signature. */
export function pngFile(chunks: readonly Uint8Array[]): Uint8Array {
  const out = new Uint8Array(chunks.reduce((n, c) => n + c.length, SIGNATURE.length));
  out.set(SIGNATURE);
  let at = SIGNATURE.length;
  for (const c of chunks) {
    out.set(c, at);
    at += c.length;
  }
  return out;
}

/** A map image: `samples` rows top to bottom, `channels` samples per pixel. */
export interface MapImage {
  readonly width: number;
  readonly height: number;
  readonly channels: 1 | 2 | 3 | 4;
  readonly samples: Uint8Array | Uint16Array;
  /** Tag as sRGB (rendering intent perceptual); otherwise no colour chunk. */
  readonly srgb: boolean;
}

/** The PNG file of `image`, 16-bit when its samples are a Uint16Array; `deflate` makes the zlib stream of the filtered rows. */
export function encodeMapPng(image: MapImage, deflate: (raw: Uint8Array) => Uint8Array): Uint8Array {
  const { width, height, channels, samples } = image;
  const bytes = samples instanceof Uint16Array ? 2 : 1;
  if (samples.length !== width * height * channels)
    throw new RangeError(
      `a ${width}x${height} map of ${channels} channels needs ${width * height * channels} samples, got ${samples.length}`,
    );
  const ihdr = new Uint8Array(13);
  const hv = new DataView(ihdr.buffer);
  hv.setUint32(0, width);
  hv.setUint32(4, height);
  ihdr[8] = bytes * 8;
  ihdr[9] = COLOR_TYPE[channels];
  const stride = width * channels * bytes;
  const raw = new Uint8Array(height * (stride + 1));
  const bpp = channels * bytes;
  for (let y = 0; y < height; y++) {
    const start = y * (stride + 1) + 1;
    const first = y * width * channels;
    if (bytes === 1) raw.set((samples as Uint8Array).subarray(first, first + width * channels), start);
    else
      for (let i = 0; i < width * channels; i++) {
        const v = samples[first + i]; // PNG is big-endian
        raw[start + 2 * i] = v >>> 8;
        raw[start + 2 * i + 1] = v & 255;
      }
  }
  // Filter Sub on every row (cheap, and good on smooth maps), applied back to front in place.
  for (let y = 0; y < height; y++) {
    const start = y * (stride + 1);
    raw[start] = 1;
    for (let i = stride; i > bpp; i--) raw[start + i] = (raw[start + i] - raw[start + i - bpp]) & 255;
  }
  const parts = [pngChunk('IHDR', ihdr)];
  if (image.srgb) parts.push(pngChunk('sRGB', Uint8Array.of(0)));
  parts.push(pngChunk('IDAT', deflate(raw)), pngChunk('IEND', new Uint8Array(0)));
  return pngFile(parts);
}
