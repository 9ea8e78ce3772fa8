/**
 * PNG row filters for 8-bit RGBA (PNG spec 9.2): Up, computed four bytes at a time in
 * 32-bit words (a 2048x2048 image filters in milliseconds), and Paeth, byte by byte and
 * several times slower. Measured on texgraph's examples at zlib levels 1 to 3, Up gave the
 * smallest files of None, Sub, Up, Average and Paeth on nearly every image (Paeth only
 * wins from level 6, where deflate itself finds more); per-row choice by the spec's
 * sum-of-residuals heuristic (12.8) picked worse than Up everywhere.
 */

/** The filters the encoder uses. */
export type RowFilter = 'up' | 'paeth';

const HIGH = 0x80808080;
const LOW = 0x7f7f7f7f;

/** Bytewise (x - y) mod 256 of the four bytes of two words, with no borrow between bytes. */
function sub4(x: number, y: number): number {
  return ((x | HIGH) - (y & LOW)) ^ ((x ^ ~y) & HIGH);
}

/** Paeth (PNG spec 9.4) of `row` under `prev` into `out`, bytes. */
function paeth(row: Uint8Array, prev: Uint8Array, out: Uint8Array): void {
  const n = row.length;
  for (let i = 0; i < 4; i++) out[i] = (row[i] - prev[i]) & 255;
  for (let i = 4; i < n; i++) {
    const a = row[i - 4];
    const b = prev[i];
    const c = prev[i - 4];
    const p = a + b - c;
    const pa = p > a ? p - a : a - p;
    const pb = p > b ? p - b : b - p;
    const pc = p > c ? p - c : c - p;
    const pred = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
    out[i] = (row[i] - pred) & 255;
  }
}

/**
 * Filters `rows` rows for the zlib stream, rows of stride + 1 bytes (the filter type,
 * then the residuals). `rowAt(r)` is row r of the batch, top first, as 32-bit words;
 * `prev` is the row above the batch (zeros at the top of the image).
 */
export function filterRows(
  filter: RowFilter,
  rows: number,
  stride: number,
  rowAt: (r: number) => Uint32Array,
  prev: Uint32Array,
): Buffer {
  const out = Buffer.allocUnsafe(rows * (stride + 1));
  const scratch = new Uint32Array(stride >> 2);
  const scratchBytes = new Uint8Array(scratch.buffer);
  const bytes = (w: Uint32Array) => new Uint8Array(w.buffer, w.byteOffset, w.byteLength);
  let above = prev;
  for (let r = 0; r < rows; r++) {
    const row = rowAt(r);
    if (filter === 'paeth') paeth(bytes(row), bytes(above), scratchBytes);
    else for (let i = 0; i < row.length; i++) scratch[i] = sub4(row[i], above[i]);
    const at = r * (stride + 1);
    out[at] = filter === 'paeth' ? 4 : 2;
    out.set(scratchBytes, at + 1);
    above = row;
  }
  return out;
}

/** `data` as 32-bit words (copied when it does not start on a 4-byte boundary). */
export function wordView(data: Uint8Array, bytes: number): Uint32Array {
  if (data.byteOffset % 4 === 0) return new Uint32Array(data.buffer, data.byteOffset, bytes >> 2);
  return new Uint32Array(data.slice(0, bytes).buffer);
}
