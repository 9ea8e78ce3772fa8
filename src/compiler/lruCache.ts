/**
 * A least-recently-used cache bounded by entry count and by total weight (the caller's
 * measure of memory, e.g. a text's length): an editor session that types through
 * thousands of versions of a 10,000-line code node keeps only the recent ones.
 */
export class LruCache<V> {
  // A Map iterates in insertion order: re-inserting on a hit makes the first key the oldest.
  private readonly entries = new Map<string, { readonly value: V; readonly weight: number }>();
  private total = 0;

  constructor(
    private readonly maxEntries: number,
    private readonly maxWeight: number,
  ) {}

  get(key: string): V | undefined {
    const hit = this.entries.get(key);
    if (!hit) return undefined;
    this.entries.delete(key);
    this.entries.set(key, hit);
    return hit.value;
  }

  /** Stores `value`; entries too heavy to keep at all are not stored. */
  set(key: string, value: V, weight: number): void {
    const old = this.entries.get(key);
    if (old) {
      this.entries.delete(key);
      this.total -= old.weight;
    }
    if (weight > this.maxWeight) return;
    this.entries.set(key, { value, weight });
    this.total += weight;
    for (const [oldest, entry] of this.entries) {
      if (this.entries.size <= this.maxEntries && this.total <= this.maxWeight) break;
      this.entries.delete(oldest);
      this.total -= entry.weight;
    }
  }

  get size(): number {
    return this.entries.size;
  }

  /** The summed weight of what is kept. */
  get weight(): number {
    return this.total;
  }
}
