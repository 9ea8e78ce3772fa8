/**
 * Palette search: ranks node definitions for a typed query over their title, type,
 * category and keywords.
 *
 * Hand-written rather than fuse.js or fuzzysort: the palette needs explicit tiers (an
 * exact name beats a prefix, which beats a word prefix, a substring, then a scattered
 * subsequence) and British/American spellings treated as one word ("colour" = "color"),
 * over about a hundred short entries. fuse.js scores by approximate (Bitap) match
 * distance and location under a threshold, so tiers would have to be tuned out of its
 * weights; fuzzysort ranks subsequence matches only and knows nothing of spelling
 * variants. A small deterministic scorer states the tiers directly and is tested on them.
 */
import type { NodeDefinition } from './types';
import { categories } from './library';

/** What search reads from an entry: library definitions, or palette entries shaped like them. */
export type Searchable = Pick<NodeDefinition, 'title' | 'type' | 'category' | 'keywords'>;

/** Scores of the match tiers for one query word against one field (higher is better). */
export const MATCH_SCORE = {
  exact: 100,
  prefix: 80,
  word: 70,
  wordPrefix: 60,
  substring: 40,
  subsequence: 20,
} as const;

// How much a match in each field counts: what the node is called matters most, and a
// word of the title or the category beats a keyword ("noise" lists the noise nodes
// before domain warp, which only mentions noise).
const FIELD_WEIGHT = { title: 1, type: 0.9, category: 0.7, keyword: 0.65 } as const;

// Spelling variants folded to one form on both sides of a comparison.
const SPELLINGS: readonly (readonly [RegExp, string])[] = [
  [/colour/g, 'color'],
  [/grey/g, 'gray'],
  [/centre/g, 'center'],
  [/maths/g, 'math'],
  [/isation/g, 'ization'],
  [/normalis/g, 'normaliz'],
  [/quantis/g, 'quantiz'],
  [/randomis/g, 'randomiz'],
];

/** Lower-case, accents removed, separators as spaces, spelling variants folded. */
export function normalizeSearchText(text: string): string {
  let s = text
    .replace(/([a-z])([A-Z])/g, '$1 $2')
    .normalize('NFKD')
    .replace(/[\u0300-\u036f]/g, '')
    .toLowerCase()
    .replace(/[/_\-.,:;()]+/g, ' ')
    .replace(/\s+/g, ' ')
    .trim();
  for (const [from, to] of SPELLINGS) s = s.replace(from, to);
  return s;
}

/** The best tier score of query word `w` in normalised field `f` (0: no match). */
export function matchScore(w: string, f: string): number {
  if (w === '' || f === '') return 0;
  if (f === w) return MATCH_SCORE.exact;
  // Shorter fields rank first within a tier: "perl" is more "Perlin" than "Perlin Noise 4D".
  const closeness = (len: number) => (9 * w.length) / len;
  if (f.startsWith(w)) return MATCH_SCORE.prefix + closeness(f.length);
  const words = f.split(' ');
  if (words.includes(w)) return MATCH_SCORE.word;
  const prefixed = words.filter((x) => x.startsWith(w));
  if (prefixed.length) return MATCH_SCORE.wordPrefix + closeness(Math.min(...prefixed.map((x) => x.length)));
  if (f.includes(w)) return MATCH_SCORE.substring;
  const span = subsequenceSpan(w, f);
  return span > 0 ? MATCH_SCORE.subsequence + (9 * w.length) / span : 0;
}

/**
 * The shortest stretch of `f` holding the characters of `w` in order, starting at the
 * beginning of a word of `f` (so "trb" finds "turbulence" but "ise" does not find
 * "noise"); 0 when there is none.
 */
function subsequenceSpan(w: string, f: string): number {
  if (w.length < 2) return 0;
  let best = 0;
  for (let start = 0; start < f.length; start++) {
    if (f[start] !== w[0] || (start > 0 && f[start - 1] !== ' ')) continue;
    let i = 1;
    let j = start + 1;
    for (; i < w.length && j < f.length; j++) if (f[j] === w[i]) i++;
    if (i === w.length && (best === 0 || j - start < best)) best = j - start;
  }
  return best;
}

interface Fields {
  readonly title: string;
  readonly type: readonly string[];
  readonly keyword: readonly string[];
  readonly category: readonly string[];
}

const categoryTitle = new Map(categories.map((c) => [c.id as string, c.title]));
const categoryOrder = new Map(categories.map((c, i) => [c.id as string, i]));

function fieldsOf(entry: Searchable): Fields {
  const name = entry.type.slice(entry.type.lastIndexOf('/') + 1);
  return {
    title: normalizeSearchText(entry.title),
    type: [normalizeSearchText(entry.type), normalizeSearchText(name)],
    keyword: entry.keywords.map(normalizeSearchText),
    category: [normalizeSearchText(entry.category), normalizeSearchText(categoryTitle.get(entry.category) ?? '')],
  };
}

function bestOf(w: string, fields: readonly string[]): number {
  let best = 0;
  for (const f of fields) best = Math.max(best, matchScore(w, f));
  return best;
}

/** How well `entry` matches the query (0: not at all). Every word of the query must match some field. */
export function searchScore(query: string, entry: Searchable): number {
  const q = normalizeSearchText(query);
  if (q === '') return 0;
  const fields = fieldsOf(entry);
  let total = 0;
  for (const w of q.split(' ')) {
    const score = Math.max(
      FIELD_WEIGHT.title * matchScore(w, fields.title),
      FIELD_WEIGHT.type * bestOf(w, fields.type),
      FIELD_WEIGHT.keyword * bestOf(w, fields.keyword),
      FIELD_WEIGHT.category * bestOf(w, fields.category),
    );
    if (score === 0) return 0;
    total += score;
  }
  // A several-word query that reads like the title ("colour ramp") beats one scattered over fields.
  if (q.includes(' ')) total += matchScore(q, fields.title) / 2;
  return total;
}

function paletteIndex(entry: Searchable): number {
  return categoryOrder.get(entry.category) ?? categories.length;
}

/**
 * Definitions matching `query`, best first; ties keep palette order (category order,
 * then the order given). An empty query lists every definition in palette order.
 */
export function searchNodes<T extends Searchable>(query: string, definitions: readonly T[]): T[] {
  const ranked = definitions.map((definition, index) => ({
    definition,
    index,
    palette: paletteIndex(definition),
    score: 0,
  }));
  const byPalette = (a: (typeof ranked)[number], b: (typeof ranked)[number]) =>
    a.palette - b.palette || a.index - b.index;
  if (normalizeSearchText(query) === '') return ranked.sort(byPalette).map((r) => r.definition);
  for (const r of ranked) r.score = searchScore(query, r.definition);
  return ranked
    .filter((r) => r.score > 0)
    .sort((a, b) => b.score - a.score || byPalette(a, b))
    .map((r) => r.definition);
}
