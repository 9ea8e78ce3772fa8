/**
 * Turns per-corner vertices (an OBJ's face corners) into indexed vertices: corners whose
 * attributes are bit-for-bit equal become one. A hash table over the 32-bit words rather
 * than a Map of strings, so 3 million triangles weld in seconds and without a string per
 * corner.
 */

export interface WeldedVertices {
  /** For each soup vertex, its welded vertex. */
  readonly remap: Uint32Array;
  /** For each welded vertex, the soup vertex it came from (first seen). */
  readonly first: Uint32Array;
}

/**
 * Welds `count` vertices whose attributes are `streams` (each a Float32Array with its size
 * per vertex): two vertices weld when every stream's values are equal.
 */
export function weldVertices(
  count: number,
  streams: readonly { data: Float32Array | Uint32Array; size: number }[],
): WeldedVertices {
  const words = streams.map((s) => ({
    bits: new Uint32Array(s.data.buffer, s.data.byteOffset, s.data.length),
    size: s.size,
  }));
  let capacity = 1;
  while (capacity < count * 2) capacity *= 2;
  const table = new Int32Array(capacity).fill(-1);
  const remap = new Uint32Array(count);
  const firstOf = new Uint32Array(count);
  let welded = 0;
  const equal = (a: number, b: number) => {
    for (const { bits, size } of words)
      for (let c = 0; c < size; c++) if (bits[a * size + c] !== bits[b * size + c]) return false;
    return true;
  };
  for (let v = 0; v < count; v++) {
    let h = 0x811c9dc5;
    for (const { bits, size } of words)
      for (let c = 0; c < size; c++) h = Math.imul(h ^ bits[v * size + c], 0x01000193);
    let slot = (h ^ (h >>> 15)) & (capacity - 1);
    for (;;) {
      const at = table[slot];
      if (at === -1) {
        table[slot] = welded;
        firstOf[welded] = v;
        remap[v] = welded++;
        break;
      }
      if (equal(firstOf[at], v)) {
        remap[v] = at;
        break;
      }
      slot = (slot + 1) & (capacity - 1);
    }
  }
  return { remap, first: firstOf.slice(0, welded) };
}
