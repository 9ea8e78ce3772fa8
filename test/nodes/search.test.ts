import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  MATCH_SCORE,
  matchScore,
  normalizeSearchText,
  searchNodes,
  searchScore,
  type Searchable,
} from '../../src/nodes/search';
import { categories, libraryNodes } from '../../src/nodes/library';
import type { NodeCategory } from '../../src/nodes/types';

const entry = (type: string, title: string, keywords: string[] = []): Searchable => ({
  type,
  title,
  category: type.split('/')[0] as NodeCategory,
  keywords,
});

// A palette like the real one, with the noise nodes another engineer is writing.
const palette: Searchable[] = [
  entry('input/position', 'Position', ['coordinates', 'xyz']),
  entry('input/color', 'Colour', ['constant', 'rgb']),
  entry('math/add', 'Add', ['plus', 'sum']),
  entry('math/smoothstep', 'Smoothstep', ['ease']),
  entry('math/power', 'Power', ['pow', 'exponent']),
  entry('vector/length', 'Length', ['magnitude']),
  entry('noise/perlin3', 'Perlin Noise', ['gradient noise', 'improved noise']),
  entry('noise/simplex3', 'Simplex Noise', ['gradient noise']),
  entry('fractal/fbm', 'Fractal Sum', ['fbm', '1/f', 'octaves']),
  entry('fractal/turbulence', 'Turbulence', ['abs', 'wisps', 'marble']),
  entry('pattern/stripes', 'Stripes', ['marble', 'sine']),
  entry('color/ramp', 'Colour Ramp', ['gradient', 'transfer function']),
  entry('color/mix', 'Mix Colours', ['blend']),
  entry('output/surface', 'Output', ['result']),
];
const types = (hits: readonly Searchable[]) => hits.map((h) => h.type);

describe('matchScore tiers', () => {
  it('ranks exact > prefix > word > word prefix > substring > subsequence > none', () => {
    const scores = [
      matchScore('perlin', 'perlin'),
      matchScore('perl', 'perlin noise'),
      matchScore('noise', 'perlin noise'),
      matchScore('noi', 'perlin noise'),
      matchScore('rlin', 'perlin noise'),
      matchScore('prln', 'perlin noise'),
      matchScore('xyz', 'perlin noise'),
    ];
    expect(scores[0]).toBe(MATCH_SCORE.exact);
    for (let i = 1; i < scores.length; i++) expect(scores[i], `tier ${i}`).toBeLessThan(scores[i - 1]);
    expect(scores[6]).toBe(0);
  });

  it('keeps every tier inside its band whatever the lengths', () => {
    fc.assert(
      fc.property(fc.stringMatching(/^[a-z]{1,8}$/), fc.stringMatching(/^[a-z]{0,8}$/), (w, rest) => {
        const prefix = matchScore(w, w + 'q' + rest);
        expect(prefix).toBeGreaterThan(MATCH_SCORE.prefix);
        expect(prefix).toBeLessThan(MATCH_SCORE.exact);
        const wordPrefix = matchScore(w, `9 ${w}q${rest}`);
        expect(wordPrefix).toBeGreaterThan(MATCH_SCORE.wordPrefix);
        expect(wordPrefix).toBeLessThan(MATCH_SCORE.word);
      }),
    );
  });

  it('matches subsequences only from the start of a word', () => {
    expect(matchScore('trb', 'turbulence')).toBeGreaterThan(0);
    expect(matchScore('ise', 'noise')).toBe(MATCH_SCORE.substring); // a substring, not a subsequence
    expect(matchScore('urbl', 'turbulence')).toBe(0);
  });
});

describe('normalizeSearchText', () => {
  it('folds case, separators, camelCase and British spellings', () => {
    expect(normalizeSearchText('Colour Ramp')).toBe('color ramp');
    expect(normalizeSearchText('noise/perlin3')).toBe('noise perlin3');
    expect(normalizeSearchText('one_minus')).toBe('one minus');
    expect(normalizeSearchText('rgbToHsv')).toBe('rgb to hsv');
    expect(normalizeSearchText('Normalise  GREY centre')).toBe('normalize gray center');
    expect(normalizeSearchText('Crème')).toBe('creme');
  });
});

describe('searchNodes', () => {
  it('finds Perlin from "perl" and turbulence from "turb", first', () => {
    expect(types(searchNodes('perl', palette))[0]).toBe('noise/perlin3');
    expect(types(searchNodes('turb', palette))[0]).toBe('fractal/turbulence');
    expect(types(searchNodes('PERL', palette))[0]).toBe('noise/perlin3');
  });

  it('treats "colour" and "color" alike', () => {
    const british = types(searchNodes('colour', palette));
    expect(types(searchNodes('color', palette))).toEqual(british);
    expect(british).toEqual(expect.arrayContaining(['input/color', 'color/ramp', 'color/mix']));
    // An exact title beats title prefixes, which beat a category match.
    expect(british[0]).toBe('input/color');
    expect(british.indexOf('color/ramp')).toBeLessThan(british.indexOf('color/mix'));
  });

  it('puts the title match before keyword and category matches', () => {
    const hits = types(searchNodes('noise', palette));
    expect(hits.slice(0, 2)).toEqual(['noise/perlin3', 'noise/simplex3']);
    const marble = types(searchNodes('marble', palette));
    expect(marble).toEqual(['fractal/turbulence', 'pattern/stripes']); // both keyword hits: palette order
  });

  it('requires every word, and prefers the whole phrase in the title', () => {
    expect(types(searchNodes('colour ramp', palette))[0]).toBe('color/ramp');
    expect(types(searchNodes('gradient perlin', palette))).toEqual(['noise/perlin3']);
    expect(searchNodes('perlin zebra', palette)).toEqual([]);
  });

  it('searches types and keywords too, and finds scattered letters last', () => {
    expect(types(searchNodes('fbm', palette))[0]).toBe('fractal/fbm');
    expect(types(searchNodes('pow', palette))[0]).toBe('math/power');
    expect(types(searchNodes('smstp', palette))).toEqual(['math/smoothstep']);
    expect(searchNodes('qqq', palette)).toEqual([]);
  });

  it('lists everything in palette order for an empty query', () => {
    const shuffled = [...palette].reverse();
    const all = searchNodes('   ', shuffled);
    expect(all).toHaveLength(palette.length);
    const order = categories.map((c) => c.id as string);
    const indices = all.map((d) => order.indexOf(d.category));
    expect(indices).toEqual([...indices].sort((a, b) => a - b));
    // Within a category the given order stays: noise/simplex3 came before noise/perlin3.
    expect(types(all.filter((d) => d.category === 'noise'))).toEqual(['noise/simplex3', 'noise/perlin3']);
  });

  it('ranks by score, never returns a non-match, and keeps the given objects', () => {
    fc.assert(
      fc.property(fc.stringMatching(/^ ?[a-z][a-z ]{0,5}$/), (query) => {
        const hits = searchNodes(query, palette);
        const scores = hits.map((h) => searchScore(query, h));
        expect(scores.every((s) => s > 0)).toBe(true);
        expect([...scores].sort((a, b) => b - a)).toEqual(scores);
        for (const h of hits) expect(palette).toContain(h);
        expect(hits.length).toBe(palette.filter((p) => searchScore(query, p) > 0).length);
      }),
    );
  });

  it('finds every library node by its title, first or tied with the same title', () => {
    for (const def of libraryNodes) {
      const hits = searchNodes(def.title, libraryNodes);
      expect(hits, def.type).toContain(def);
      expect(normalizeSearchText(hits[0].title), def.type).toBe(normalizeSearchText(def.title));
    }
  });

  it('finds library nodes by the names people type', () => {
    const first = (q: string) => searchNodes(q, libraryNodes)[0]?.type;
    expect(first('remap')).toBe('math/remap');
    expect(first('map range')).toBe('math/remap');
    expect(first('lerp')).toBe('math/mix');
    expect(first('colour ramp')).toBe('color/ramp');
    expect(first('color ramp')).toBe('color/ramp');
    expect(first('brick')).toBe('pattern/bricks');
    expect(first('hsv')).toBe('color/hsv_to_rgb'); // title prefix beats keyword
    expect(first('hsv adjust')).toBe('color/hsv_adjust');
    expect(first('hue')).toBe('color/hsv_adjust');
    expect(first('checkerboard')).toBe('pattern/checker');
    // A word of the title or the category beats a keyword.
    const noise = searchNodes('noise', libraryNodes);
    const warp = noise.findIndex((d) => d.type === 'coord/domain_warp');
    expect(warp).toBeGreaterThan(0);
    expect(noise.slice(0, warp).every((d) => d.category === 'noise' || d.title.toLowerCase().includes('noise'))).toBe(
      true,
    );
  });
});
