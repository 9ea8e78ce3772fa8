/**
 * A PNG encoder for RGBA8 pixels (PNG spec, ISO/IEC 15948): one IDAT of unfiltered rows,
 * deflated with the platform's CompressionStream ('deflate' is the zlib stream PNG wants).
 * Exact bytes, unlike a canvas round trip, which premultiplies alpha and so changes the
 * colour of every pixel that is not opaque.
 */
import { pngChunk as chunk, pngFile } from '../export/mapPng';

async function deflate(data: Uint8Array): Promise<Uint8Array> {
  const stream = new Blob([data as Uint8Array<ArrayBuffer>]).stream().pipeThrough(new CompressionStream('deflate'));
  return new Uint8Array(await new Response(stream).arrayBuffer());
}

/** The PNG file of width x height RGBA8 `pixels` (top row first, not premultiplied). */
export async function encodePng(
  pixels: Uint8Array | Uint8ClampedArray,
  width: number,
  height: number,
): Promise<Uint8Array> {
  if (pixels.length !== width * height * 4)
    throw new RangeError(
      `encodePng: ${pixels.length} bytes is not ${width}x${height} RGBA pixels (${width * height * 4} bytes)`,
    );
  const header = new Uint8Array(13);
  const hv = new DataView(header.buffer);
  hv.setUint32(0, width);
  hv.setUint32(4, height);
  header.set([8, 6, 0, 0, 0], 8); // 8 bits, RGBA, deflate, no filter method choice, no interlace
  const row = width * 4;
  const raw = new Uint8Array((row + 1) * height);
  for (let y = 0; y < height; y++) raw.set(pixels.subarray(y * row, (y + 1) * row), y * (row + 1) + 1); // filter byte 0: none
  return pngFile([chunk('IHDR', header), chunk('IDAT', await deflate(raw)), chunk('IEND', new Uint8Array(0))]);
}
