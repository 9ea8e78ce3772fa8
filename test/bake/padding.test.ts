import { describe, expect, it } from 'vitest';
import { applyPadding, defaultPadding, fillBackground, paddingSources } from '../../src/bake/padding';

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
  it('copies every channel of the source texel into the padded texels and leaves the rest', () => {
    const { covered, width, height } = mask(['#..', '...']);
    const image = new Float32Array(width * height * 4);
    image.set([0.25, 0.5, 0.75, 1], 0);
    image.set([9, 9, 9, 9], 5 * 4);
    const sources = paddingSources(covered, width, height, 1);
    applyPadding(image, sources);
    expect([...image.subarray(4, 8)]).toEqual([0.25, 0.5, 0.75, 1]); // (1, 0)
    expect([...image.subarray(3 * 4, 4 * 4)]).toEqual([0.25, 0.5, 0.75, 1]); // (0, 1)
    expect([...image.subarray(2 * 4, 3 * 4)]).toEqual([0, 0, 0, 0]); // (2, 0): two away
    expect([...image.subarray(5 * 4)]).toEqual([9, 9, 9, 9]);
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

describe('fillBackground', () => {
  it('gives the texels beyond the padding the mean of the covered texels and leaves the others', () => {
    const { covered, width, height } = mask(['#..#', '....']);
    const image = new Float32Array(width * height * 2);
    image.set([1, 0.5], 0);
    image.set([3, 1.5], 3 * 2);
    image.set([7, 7], 1 * 2); // padded: keeps its value
    const sources = paddingSources(covered, width, height, 0);
    sources[1] = 0;
    fillBackground(image, sources, 2);
    expect([...image.subarray(2 * 2, 3 * 2)]).toEqual([2, 1]);
    expect([...image.subarray(4 * 2)]).toEqual([2, 1, 2, 1, 2, 1, 2, 1]);
    expect([...image.subarray(0, 2 * 2)]).toEqual([1, 0.5, 7, 7]);
  });
});
