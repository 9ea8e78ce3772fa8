/**
 * Whole-image PNG encoding for texture maps: grey, RGB or RGBA, 8 or 16 bits per sample
 * (PNG spec 11.2.2), with an sRGB chunk on colour maps and none on data maps (a gAMA or
 * sRGB chunk on data would invite viewers to colour-convert it). Maps are held whole
 * anyway (they are rendered as floats), so this is one deflate, unlike the streaming
 * RGBA8 PngWriter of colour renders.
 */
import { crc32, deflateSync } from 'node:zlib';

const SIGNATURE = Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
const COLOR_TYPE: Readonly<Record<number, number>> = { 1: 0, 2: 4, 3: 2, 4: 6 };

function chunk(type: string, data: Uint8Array): Buffer {
  const out = Buffer.alloc(12 + data.length);
  out.writeUInt32BE(data.length, 0);
  out.write(type, 4, 'latin1');
  out.set(data, 8);
  out.writeUInt32BE(crc32(out.subarray(4, 8 + data.length)) >>> 0, 8 + data.length);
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

/** The PNG file of `image`; 16-bit when its samples are a Uint16Array. */
export function encodeMapPng(image: MapImage, level = 6): Buffer {
  const { width, height, channels, samples } = image;
  const bytes = samples instanceof Uint16Array ? 2 : 1;
  if (samples.length !== width * height * channels)
    throw new RangeError(
      `a ${width}x${height} map of ${channels} channels needs ${width * height * channels} samples, got ${samples.length}`,
    );
  const ihdr = Buffer.alloc(13);
  ihdr.writeUInt32BE(width, 0);
  ihdr.writeUInt32BE(height, 4);
  ihdr[8] = bytes * 8;
  ihdr[9] = COLOR_TYPE[channels];
  const stride = width * channels * bytes;
  const raw = Buffer.alloc(height * (stride + 1));
  const bpp = channels * bytes;
  for (let y = 0; y < height; y++) {
    const row = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    if (bytes === 1) row.set((samples as Uint8Array).subarray(y * width * channels, (y + 1) * width * channels));
    else for (let i = 0, s = y * width * channels; i < width * channels; i++, s++) row.writeUInt16BE(samples[s], i * 2); // PNG is big-endian
  }
  // Filter Sub on every row (cheap, and good on smooth maps), applied back to front in place.
  for (let y = 0; y < height; y++) {
    const start = y * (stride + 1);
    raw[start] = 1;
    for (let i = stride; i > bpp; i--) raw[start + i] = (raw[start + i] - raw[start + i - bpp]) & 255;
  }
  const parts = [SIGNATURE, chunk('IHDR', ihdr)];
  if (image.srgb) parts.push(chunk('sRGB', Uint8Array.of(0)));
  parts.push(chunk('IDAT', deflateSync(raw, { level })), chunk('IEND', new Uint8Array(0)));
  return Buffer.concat(parts);
}
