// What a bench module exports (default): a name and a run() returning figures. bench/run.ts
// imports each module listed there and prints the figures; benches print nothing themselves.

/** One measured figure. */
export interface Figure {
  /** What was measured, e.g. "compile 1000 nodes". */
  readonly label: string;
  readonly value: number;
  /** 'ms', 'x', 'MB/s', ... */
  readonly unit: string;
  /** Context a reader needs: target, method, machine-dependent caveats. */
  readonly note?: string;
}

/** A benchmark module's default export. */
export interface Bench {
  readonly name: string;
  run(): Promise<readonly Figure[]> | readonly Figure[];
}

/** Median of a list of numbers. */
export function median(values: readonly number[]): number {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2;
}

/**
 * Wall time in ms of `runs` calls of `fn` (median and fastest), after `warmup` untimed
 * calls. Each call gets a fresh input from `input` (made before the clock starts), so
 * caches keyed on object identity cannot make later runs look faster than a real edit.
 */
export function timeRuns<T>(
  input: () => T,
  fn: (value: T) => unknown,
  runs: number,
  warmup = 2,
): { readonly median: number; readonly min: number } {
  for (let i = 0; i < warmup; i++) fn(input());
  const times: number[] = [];
  for (let i = 0; i < runs; i++) {
    const value = input();
    const start = performance.now();
    fn(value);
    times.push(performance.now() - start);
  }
  return { median: median(times), min: Math.min(...times) };
}
