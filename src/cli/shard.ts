/**
 * --shard K/N: the K-th of N parts of a list, as Playwright's and Jest's --shard take it
 * (K from 1). The list is sorted by path first, so every machine of a CI matrix cuts the
 * same list whatever order its shell expanded a glob in; parts differ by at most one
 * item (the first ones take the remainder, as Playwright's do).
 */
import { usageError } from './exitCodes';

/** Shard K of N, K from 1. */
export interface Shard {
  readonly index: number;
  readonly total: number;
}

/** Parses "K/N"; a usage error for anything but whole numbers with 1 <= K <= N. */
export function parseShard(text: string, command: string): Shard {
  const m = /^\s*(\d+)\s*\/\s*(\d+)\s*$/.exec(text);
  if (!m)
    throw usageError(`--shard must be K/N with whole numbers, the K-th of N parts (e.g. 2/4), got "${text}"`, command);
  const index = Number(m[1]);
  const total = Number(m[2]);
  if (total < 1) throw usageError(`--shard ${text}: N must be at least 1`, command);
  if (index < 1 || index > total)
    throw usageError(`--shard ${text}: K must be from 1 to ${total} (parts are counted from 1)`, command);
  return { index, total };
}

/** The items of `shard` of `items` sorted by code unit (the same on every machine and locale). */
export function shardOf<T>(items: readonly T[], shard: Shard, key: (item: T) => string): T[] {
  const sorted = [...items].sort((a, b) => {
    const ka = key(a);
    const kb = key(b);
    return ka < kb ? -1 : ka > kb ? 1 : 0;
  });
  const size = Math.floor(sorted.length / shard.total);
  const extra = sorted.length % shard.total;
  const k = shard.index - 1;
  const start = k * size + Math.min(k, extra);
  return sorted.slice(start, start + size + (k < extra ? 1 : 0));
}
