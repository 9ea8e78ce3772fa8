// The cache of code analyses and emitted code texts keeps the recently used entries within
// its count and weight bounds, and drops the least recently used first.
import { describe, expect, it } from 'vitest';
import { LruCache } from '../../src/compiler/lruCache';

describe('LruCache', () => {
  it('drops the least recently used entry when over its count', () => {
    const c = new LruCache<number>(2, 100);
    c.set('a', 1, 1);
    c.set('b', 2, 1);
    expect(c.get('a')).toBe(1); // a is now the most recent
    c.set('c', 3, 1);
    expect(c.get('b')).toBeUndefined();
    expect([c.get('a'), c.get('c'), c.size]).toEqual([1, 3, 2]);
  });

  it('keeps the summed weight within its bound, and does not store an entry heavier than the bound', () => {
    const c = new LruCache<string>(100, 10);
    c.set('a', 'x', 4);
    c.set('b', 'y', 4);
    c.set('c', 'z', 4);
    expect([c.get('a'), c.get('b'), c.get('c'), c.weight]).toEqual([undefined, 'y', 'z', 8]);
    c.set('huge', 'w', 11);
    expect([c.get('huge'), c.weight]).toEqual([undefined, 8]);
  });

  it('replacing a key updates its weight', () => {
    const c = new LruCache<number>(10, 10);
    c.set('a', 1, 6);
    c.set('a', 2, 3);
    expect([c.get('a'), c.weight, c.size]).toEqual([2, 3, 1]);
  });
});
