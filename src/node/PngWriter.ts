/**
 * A streaming PNG encoder (8-bit RGBA, non-interlaced): rows are filtered and fed to
 * zlib as they arrive, and the deflate output becomes IDAT chunks as it comes, so an
 * image is never held whole (a 16384x16384 render is 1 GiB raw). Row filters are chosen
 * by level (see pngFilters.ts); zlib deflates on its thread pool, so a batch compresses
 * while the caller renders the next.
 */
import { crc32, createDeflate, deflateSync, type Deflate } from 'node:zlib';
import type { Writable } from 'node:stream';
import { filterRows, wordView, type RowFilter } from './pngFilters';

export type { RowFilter } from './pngFilters';

const SIGNATURE = Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);

/** One PNG chunk: length, type, data, CRC of type + data. */
function chunk(type: string, data: Uint8Array): Buffer {
  const out = Buffer.alloc(12 + data.length);
  out.writeUInt32BE(data.length, 0);
  out.write(type, 4, 'latin1');
  out.set(data, 8);
  out.writeUInt32BE(crc32(out.subarray(4, 8 + data.length)) >>> 0, 8 + data.length);
  return out;
}

function header(width: number, height: number): Buffer {
  const ihdr = Buffer.alloc(13);
  ihdr.writeUInt32BE(width, 0);
  ihdr.writeUInt32BE(height, 4);
  ihdr[8] = 8; // bit depth
  ihdr[9] = 6; // colour type RGBA
  return Buffer.concat([SIGNATURE, chunk('IHDR', ihdr)]);
}

/** Filters `rows` rows of `words` (top row first unless `bottomUp`) under the row `prev`. */
function filterBatch(
  filter: RowFilter,
  words: Uint32Array,
  stride: number,
  rows: number,
  prev: Uint32Array,
  bottomUp = false,
): Buffer {
  const n = stride >> 2;
  const rowAt = (r: number) => {
    const at = (bottomUp ? rows - 1 - r : r) * n;
    return words.subarray(at, at + n);
  };
  return filterRows(filter, rows, stride, rowAt, prev);
}

/** The filter of a level: Up for speed, Paeth from level 6 on, where the file is meant to be small. */
function filterFor(level: number): RowFilter {
  return level >= 6 ? 'paeth' : 'up';
}

/** Encodes a whole (small) image at once; rows top to bottom. */
export function encodePng(width: number, height: number, rgba: Uint8Array, level = 6): Buffer {
  const stride = width * 4;
  const filtered = filterBatch(
    filterFor(level),
    wordView(rgba, height * stride),
    stride,
    height,
    new Uint32Array(width),
  );
  const idat = deflateSync(filtered, { level });
  return Buffer.concat([header(width, height), chunk('IDAT', idat), chunk('IEND', new Uint8Array(0))]);
}

/** Options of a PngWriter. */
export interface PngWriterOptions {
  /** zlib level 0-9; default DEFAULT_PNG_LEVEL, chosen for speed. */
  readonly level?: number;
  /** The row filter: 'up' (fast) or 'paeth'; default Paeth from level 6 on, Up below. */
  readonly filter?: RowFilter;
}

/**
 * The default zlib level. Measured on the 2048x2048 fBm of bench/pngExport.ts: level 2
 * with Up deflates about 5x faster than level 6 with Paeth for a file about 1.2x as
 * large; level 1 crossed 1.3x.
 */
export const DEFAULT_PNG_LEVEL = 2;

/** Encodes rows as they come into `out`; call writeRows top to bottom, then end(). */
export class PngWriter {
  private readonly deflate: Deflate;
  private readonly stride: number;
  private readonly filter: RowFilter;
  private prev: Uint32Array;
  private rowsWritten = 0;
  private pending: Promise<void> = Promise.resolve();
  private failure: Error | null = null;
  private readonly finished: Promise<void>;

  constructor(
    private readonly out: Writable,
    readonly width: number,
    readonly height: number,
    options: PngWriterOptions = {},
  ) {
    if (
      !Number.isInteger(width) ||
      !Number.isInteger(height) ||
      width < 1 ||
      height < 1 ||
      width > 2 ** 31 - 1 ||
      height > 2 ** 31 - 1
    ) {
      throw new RangeError(
        `PNG size ${width}x${height} is not possible: width and height must be whole numbers from 1 to 2^31-1.`,
      );
    }
    this.stride = width * 4;
    this.prev = new Uint32Array(width);
    const level = options.level ?? DEFAULT_PNG_LEVEL;
    this.filter = options.filter ?? filterFor(level);
    // Large output chunks: each zlib work item then does real work while the main thread renders.
    this.deflate = createDeflate({ level, chunkSize: 1 << 22 });
    this.deflate.on('data', (data: Buffer) => {
      if (!this.out.write(chunk('IDAT', data))) {
        this.deflate.pause();
        this.out.once('drain', () => this.deflate.resume());
      }
    });
    this.finished = new Promise((resolve, reject) => {
      this.deflate.on('end', resolve);
      this.deflate.on('error', reject);
      this.out.on('error', reject);
    });
    this.finished.catch((e: Error) => (this.failure = e));
    this.out.write(header(width, height));
  }

  /**
   * Adds `rows` rows of RGBA8 pixels. `order` says how `data` is laid out: 'top-down', or
   * 'bottom-up' as GL reads back. Resolves when the previous batch has been compressed,
   * so at most two batches are in memory; `data` may be reused as soon as it resolves.
   */
  async writeRows(data: Uint8Array, rows: number, order: 'top-down' | 'bottom-up' = 'top-down'): Promise<void> {
    if (this.failure) throw this.failure;
    if (this.rowsWritten + rows > this.height)
      throw new RangeError(`PNG: ${this.rowsWritten + rows} rows written to a ${this.height}-row image.`);
    if (data.length < rows * this.stride)
      throw new RangeError(`PNG: ${rows} rows need ${rows * this.stride} bytes, got ${data.length}.`);
    const words = wordView(data, rows * this.stride);
    const filtered = filterBatch(this.filter, words, this.stride, rows, this.prev, order === 'bottom-up');
    // Keep the last row for the next batch's filter: `data` may be overwritten after we return.
    const last = (order === 'top-down' ? rows - 1 : 0) * this.width;
    this.prev = words.slice(last, last + this.width);
    this.rowsWritten += rows;
    await this.pending;
    this.pending = new Promise<void>((resolve) => {
      if (this.deflate.write(filtered)) resolve();
      else this.deflate.once('drain', resolve);
    });
    if (this.failure) throw this.failure;
  }

  /** Flushes the compressed data and the end chunk; resolves when `out` has it all. */
  async end(): Promise<void> {
    if (this.rowsWritten !== this.height)
      throw new Error(`PNG: ${this.rowsWritten} of ${this.height} rows were written before end().`);
    await this.pending;
    this.deflate.end();
    await this.finished;
    if (this.failure) throw this.failure;
    // end()'s callback also reports a failed last write: a PNG without its end is not finished.
    await new Promise<void>((resolve, reject) => {
      this.out.once('error', reject);
      this.out.end(chunk('IEND', new Uint8Array(0)), (e?: Error | null) => (e ? reject(e) : resolve()));
    });
  }
}
