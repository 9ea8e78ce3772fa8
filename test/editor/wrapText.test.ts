import { describe, expect, it } from 'vitest';
import { wrapText } from '../../src/editor/draw/wrapText';

// every character 1 unit wide: widths are lengths
const measure = (s: string) => s.length;

describe('wrapText', () => {
  it('keeps a title that fits on one line', () => {
    expect(wrapText('Scale x2', 10, 2, measure)).toEqual(['Scale x2']);
  });

  it('breaks a long title at spaces so every word shows', () => {
    expect(wrapText('Rotate about axis', 12, 2, measure)).toEqual(['Rotate about', 'axis']);
    expect(wrapText('Sine to a pattern', 10, 2, measure)).toEqual(['Sine to a', 'pattern']);
  });

  it('cuts only the last line, with an ellipsis, when the lines run out', () => {
    const lines = wrapText('White to brown through cream and amber', 12, 2, measure);
    expect(lines).toHaveLength(2);
    expect(lines[0]).toBe('White to');
    expect(lines[1].endsWith('…')).toBe(true);
    expect(lines[1].length).toBeLessThanOrEqual(12);
  });

  it('breaks a name too long for a line where it breaks naturally', () => {
    expect(wrapText('turbulence(position)', 12, 2, measure)).toEqual(['turbulence(', 'position)']);
    expect(wrapText('n_sum(position)', 10, 2, measure)).toEqual(['n_sum(', 'position)']);
  });

  it('cuts a single word wider than the line that has no place to break', () => {
    expect(wrapText('Turbulenceturbulence', 8, 2, measure)).toEqual(['Turbule…']);
    expect(wrapText('a Turbulenceturbulence', 8, 2, measure)).toEqual(['a', 'Turbule…']);
  });

  it('never returns a line wider than allowed', () => {
    for (const title of ['sin(x + turbulence)', 'Slice at z = 0.4', 'x', 'Band limited stripes of marble'])
      for (const width of [3, 6, 9, 14])
        for (const line of wrapText(title, width, 2, measure)) expect(line.length).toBeLessThanOrEqual(width);
  });
});
