import { PassThrough } from 'node:stream';
import { inflateSync } from 'node:zlib';
import { PNG } from 'pngjs';
import { describe, expect, it } from 'vitest';
import { DEFAULT_PNG_LEVEL, encodePng, PngWriter, type PngWriterOptions } from '../../src/node/PngWriter';

function image(width: number, height: number, seed: number): Uint8Array {
  const data = new Uint8Array(width * height * 4);
  let s = seed;
  for (let i = 0; i < data.length; i++) {
    // A mix of smooth gradients and noise, so every Paeth branch is taken.
    s = (s * 1103515245 + 12345) >>> 0;
    const x = (i >> 2) % width;
    const y = Math.floor((i >> 2) / width);
    data[i] = i % 4 === 3 ? 255 - ((x * y) & 15) : (x * 3 + y * 5 + (i % 4) * 40 + ((s >>> 16) & 7)) & 255;
  }
  return data;
}

async function collect(run: (out: PassThrough) => Promise<void>): Promise<Buffer> {
  const out = new PassThrough();
  const parts: Buffer[] = [];
  out.on('data', (b: Buffer) => parts.push(b));
  await run(out);
  return Buffer.concat(parts);
}

describe('PngWriter', () => {
  it.each([
    [1, 1],
    [7, 5],
    [64, 48],
    [300, 17],
  ])('streams a %ix%i image in batches that pngjs decodes to the same pixels', async (w, h) => {
    const px = image(w, h, w * 31 + h);
    const png = await collect(async (out) => {
      const writer = new PngWriter(out, w, h, { level: 9 });
      // Batches of 3 rows, each given bottom row first as GL reads them back.
      for (let top = 0; top < h; top += 3) {
        const rows = Math.min(3, h - top);
        const batch = new Uint8Array(rows * w * 4);
        for (let r = 0; r < rows; r++)
          batch.set(px.subarray((top + r) * w * 4, (top + r + 1) * w * 4), (rows - 1 - r) * w * 4);
        await writer.writeRows(batch, rows, 'bottom-up');
        batch.fill(0); // the writer must not keep references to a batch it has returned from
      }
      await writer.end();
    });
    const decoded = PNG.sync.read(png);
    expect([decoded.width, decoded.height]).toEqual([w, h]);
    expect(Buffer.compare(decoded.data, Buffer.from(px))).toBe(0);
  });

  it('encodes small images at once identically decodable', () => {
    const px = image(33, 21, 5);
    const decoded = PNG.sync.read(encodePng(33, 21, px));
    expect(Buffer.compare(decoded.data, Buffer.from(px))).toBe(0);
  });

  it('refuses too many rows, too little data, and an early end', async () => {
    const out = new PassThrough();
    out.resume();
    const writer = new PngWriter(out, 4, 2);
    await expect(writer.writeRows(new Uint8Array(8), 1)).rejects.toThrow(/need 16 bytes/);
    await expect(writer.writeRows(new Uint8Array(48), 3)).rejects.toThrow(/3 rows written to a 2-row image/);
    await writer.writeRows(new Uint8Array(16), 1);
    await expect(writer.end()).rejects.toThrow(/1 of 2 rows/);
    expect(() => new PngWriter(out, 0, 5)).toThrow(RangeError);
  });
});

/** The filter type byte of each row, from the decompressed IDAT data. */
function rowFilters(png: Buffer, width: number, height: number): number[] {
  const parts: Buffer[] = [];
  for (let at = 8; at < png.length;) {
    const length = png.readUInt32BE(at);
    if (png.toString('latin1', at + 4, at + 8) === 'IDAT') parts.push(png.subarray(at + 8, at + 8 + length));
    at += 12 + length;
  }
  const raw = inflateSync(Buffer.concat(parts));
  return Array.from({ length: height }, (_, r) => raw[r * (width * 4 + 1)]);
}

describe('PngWriter levels and filters', () => {
  const [w, h] = [300, 37];
  const px = image(w, h, 99);

  async function writeAt(options: PngWriterOptions): Promise<Buffer> {
    return collect(async (out) => {
      const writer = new PngWriter(out, w, h, options);
      // uneven batches, bottom row first, from an unaligned view (filters read 32-bit words)
      for (let top = 0; top < h; top += 10) {
        const rows = Math.min(10, h - top);
        const backing = new Uint8Array(rows * w * 4 + 1);
        const batch = backing.subarray(1);
        for (let r = 0; r < rows; r++)
          batch.set(px.subarray((top + r) * w * 4, (top + r + 1) * w * 4), (rows - 1 - r) * w * 4);
        await writer.writeRows(batch, rows, 'bottom-up');
      }
      await writer.end();
    });
  }

  it.each([0, 1, 2, 3, 4, 5, 6, 7, 8, 9])('level %i decodes (pngjs) to the same pixels', async (level) => {
    const decoded = PNG.sync.read(await writeAt({ level }));
    expect(Buffer.compare(decoded.data, Buffer.from(px))).toBe(0);
  });

  it.each(['up', 'paeth'] as const)('the %s filter decodes to the same pixels at levels 1 and 9', async (filter) => {
    for (const level of [1, 9])
      expect(Buffer.compare(PNG.sync.read(await writeAt({ level, filter })).data, Buffer.from(px))).toBe(0);
  });

  it('filters rows with Up by default and below level 6, with Paeth from level 6 on', async () => {
    expect(DEFAULT_PNG_LEVEL).toBeLessThan(6);
    expect(new Set(rowFilters(await writeAt({}), w, h))).toEqual(new Set([2]));
    expect(new Set(rowFilters(await writeAt({ level: 5 }), w, h))).toEqual(new Set([2]));
    expect(new Set(rowFilters(await writeAt({ level: 6 }), w, h))).toEqual(new Set([4]));
    expect(new Set(rowFilters(await writeAt({ level: 1, filter: 'paeth' }), w, h))).toEqual(new Set([4]));
  });
});
