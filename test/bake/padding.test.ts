import { describe, expect, it } from 'vitest';
import { applyPadding, defaultPadding, paddingPlan, paddingSources } from '../../src/bake/padding';

/** A width x height coverage mask from rows of '#' (covered) and '.' (empty). */
function mask(rows: string[]): { covered: Uint8Array; width: number; height: number } {
  const width = rows[0].length;
  const covered = new Uint8Array(
    rows
      .join('')
      .split('')
      .map((c) => (c === '#' ? 1 : 0)),
  );
  return { covered, width, height: rows.length };
}

describe('paddingSources', () => {
  it('keeps covered texels as their own source and fills empty ones within the radius from the nearest island', () => {
    const { covered, width, height } = mask(['#.........', '..........', '.........#']);
    const sources = paddingSources(covered, width, height, 3);
    const at = (x: number, y: number) => sources[y * width + x];
    expect(at(0, 0)).toBe(0);
    expect(at(9, 2)).toBe(2 * width + 9);
    // Two texels from the top-left island, seven from the other: the nearer wins; and the reverse.
    expect(at(2, 1)).toBe(0);
    expect(at(7, 1)).toBe(2 * width + 9);
    // Five and four texels from the islands (chessboard distance): beyond the radius of 3.
    expect(at(5, 0)).toBe(-1);
  });

  it('fills every texel with an infinite radius (to the next island)', () => {
    const { covered, width, height } = mask(['#...', '....', '....', '....', '....', '....', '....', '...#']);
    const sources = paddingSources(covered, width, height, Infinity);
    expect([...sources].every((s) => s === 0 || s === 7 * width + 3)).toBe(true);
    expect(sources[3 * width]).toBe(0);
    expect(sources[6 * width + 3]).toBe(7 * width + 3);
  });

  it('leaves an image without coverage unfilled', () => {
    const sources = paddingSources(new Uint8Array(6), 3, 2, Infinity);
    expect([...sources]).toEqual([-1, -1, -1, -1, -1, -1]);
  });
});

describe('applyPadding', () => {
  it('copies every channel of the source texel into the padded texels', () => {
    const { covered, width, height } = mask(['#..', '...']);
    const image = new Float32Array(width * height * 4);
    image.set([0.25, 0.5, 0.75, 1], 0);
    const sources = paddingSources(covered, width, height, 1);
    applyPadding(image, paddingPlan(sources));
    expect([...image.subarray(4, 8)]).toEqual([0.25, 0.5, 0.75, 1]); // (1, 0)
    expect([...image.subarray(3 * 4, 4 * 4)]).toEqual([0.25, 0.5, 0.75, 1]); // (0, 1)
    expect([...image.subarray(4 * 4, 5 * 4)]).toEqual([0.25, 0.5, 0.75, 1]); // (1, 1)
    // Two away, beyond the padding: the mean of the covered texels (the one).
    expect([...image.subarray(2 * 4, 3 * 4)]).toEqual([0.25, 0.5, 0.75, 1]);
    expect([...image.subarray(5 * 4)]).toEqual([0.25, 0.5, 0.75, 1]);
  });
});

describe('defaultPadding', () => {
  it('is 16 texels at 2048 and scales with the size, at least 1', () => {
    expect(defaultPadding(2048)).toBe(16);
    expect(defaultPadding(1024)).toBe(8);
    expect(defaultPadding(4096)).toBe(32);
    expect(defaultPadding(16)).toBe(1);
  });
});

describe('applyPadding beyond the padding', () => {
  it('gives the texels beyond the padding the mean of the covered texels and leaves the padded ones their source', () => {
    const { covered, width, height } = mask(['#..#', '....']);
    const image = new Float32Array(width * height * 2);
    image.set([1, 0.5], 0);
    image.set([3, 1.5], 3 * 2);
    applyPadding(image, paddingPlan(paddingSources(covered, width, height, 1)), 2);
    // (1, 0) and (0, 1), (1, 1) from the left island; (2, 0), (2, 1), (3, 1) from the right.
    expect([...image]).toEqual([1, 0.5, 1, 0.5, 3, 1.5, 3, 1.5, 1, 0.5, 1, 0.5, 3, 1.5, 3, 1.5]);
    const far = mask(['#....']);
    const row = new Float32Array(5 * 2);
    row.set([4, 2], 0);
    applyPadding(row, paddingPlan(paddingSources(far.covered, 5, 1, 1)), 2);
    expect([...row]).toEqual([4, 2, 4, 2, 4, 2, 4, 2, 4, 2]);
  });
});
