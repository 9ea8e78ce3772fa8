/** Map PNGs headless: the export module's encoder (src/export/mapPng.ts) with Node's zlib. */
import { deflateSync } from 'node:zlib';
import { encodeMapPng as encode, type MapImage } from '../export/mapPng';

export type { MapImage };

/** The PNG file of `image`; 16-bit when its samples are a Uint16Array. */
export function encodeMapPng(image: MapImage, level = 6): Buffer {
  const png = encode(image, (raw) => deflateSync(raw, { level }));
  return Buffer.from(png.buffer, png.byteOffset, png.length);
}
