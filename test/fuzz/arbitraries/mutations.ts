/**
 * Mutations of valid documents: a value somewhere replaced by a hostile one (wrong
 * type, huge or non-finite number, unicode and control characters, very deep nesting,
 * prototype-pollution keys), a property removed or added, an element duplicated. They
 * work on parsed values, so they can produce what JSON text cannot carry (NaN,
 * Infinity, -0, lone surrogates in keys).
 */
import fc from 'fast-check';

/** A location in a JSON value. */
export type Path = readonly (string | number)[];

/** Locations deeper than this are not listed (nor copied by clone): a mutation may have put 10,000 levels there. */
const MAX_DEPTH = 50;

/** Every location of a value down to MAX_DEPTH (the root included), parents before children. */
export function locations(value: unknown): { path: Path; value: unknown }[] {
  const out: { path: Path; value: unknown }[] = [];
  const work: { path: Path; value: unknown }[] = [{ path: [], value }];
  for (let next = 0; next < work.length; next++) {
    const item = work[next];
    out.push(item);
    if (item.path.length >= MAX_DEPTH) continue;
    const v = item.value;
    if (Array.isArray(v)) v.forEach((c, i) => work.push({ path: [...item.path, i], value: c }));
    else if (typeof v === 'object' && v !== null)
      for (const k of Object.keys(v)) work.push({ path: [...item.path, k], value: (v as Record<string, unknown>)[k] });
  }
  return out;
}

/** The value at `path`, or undefined. */
export function at(value: unknown, path: Path): unknown {
  let v = value;
  for (const key of path) {
    if (typeof v !== 'object' || v === null || !Object.hasOwn(v, key)) return undefined;
    v = (v as Record<string | number, unknown>)[key];
  }
  return v;
}

/** A copy of plain JSON-like data down to MAX_DEPTH (deeper parts are shared), keeping own "__proto__" keys as data. */
export function clone<T>(value: T, depth = 0): T {
  if (depth >= MAX_DEPTH) return value;
  if (Array.isArray(value)) return value.map((v) => clone(v, depth + 1)) as T;
  if (typeof value !== 'object' || value === null) return value;
  const out: Record<string, unknown> = {};
  for (const k of Object.keys(value))
    Object.defineProperty(out, k, {
      value: clone((value as Record<string, unknown>)[k], depth + 1),
      enumerable: true,
      writable: true,
      configurable: true,
    });
  return out as T;
}

/** Sets `path` in `root` to `value` as an own data property (never through a setter such as __proto__). */
export function setAt(root: unknown, path: Path, value: unknown): unknown {
  if (path.length === 0) return value;
  const parent = at(root, path.slice(0, -1));
  if (typeof parent === 'object' && parent !== null)
    Object.defineProperty(parent, path[path.length - 1], {
      value,
      enumerable: true,
      writable: true,
      configurable: true,
    });
  return root;
}

/** Nested arrays or objects `depth` levels deep, built without recursion. */
export function deepValue(depth: number, kind: 'array' | 'object'): unknown {
  let v: unknown = 0;
  for (let i = 0; i < depth; i++) v = kind === 'array' ? [v] : { a: v };
  return v;
}

/** The same nesting as JSON text (JSON.stringify of such a value would recurse). */
export function deepText(depth: number, kind: 'array' | 'object'): string {
  return kind === 'array'
    ? '['.repeat(depth) + '0' + ']'.repeat(depth)
    : '{"a":'.repeat(depth) + '0' + '}'.repeat(depth);
}

/** Stand-ins for 10,000-level nested values (see hostileValue). */
export const DEEP_ARRAY = '<10,000 nested arrays>';
export const DEEP_OBJECT = '<10,000 nested objects>';

/** A copy of a mutation value with the deep markers expanded. */
function expand(value: unknown): unknown {
  if (value === DEEP_ARRAY) return deepValue(10_000, 'array');
  if (value === DEEP_OBJECT) return deepValue(10_000, 'object');
  return clone(value);
}

/** Keys that would pollute prototypes if a parser assigned them. */
export const RESERVED = ['__proto__', 'constructor', 'prototype'] as const;

/** Hostile strings: controls, unicode edge cases, lone surrogates, long text. */
export const hostileString: fc.Arbitrary<string> = fc.oneof(
  fc.string({ unit: 'binary', maxLength: 40 }),
  fc.string({ unit: fc.integer({ min: 0, max: 0x1f }).map((c) => String.fromCharCode(c)), maxLength: 10 }),
  fc.constantFrom(
    '',
    '\u0000',
    '\ud800',
    '\udfff',
    'a\u2028b\u2029',
    '\u202eevil',
    '\ufeff',
    'e\u0301',
    '🎨🖌️',
    '\\',
    '"',
    '\u001b[2J\u001b]0;pwned\u0007',
    '__proto__',
    'constructor',
    'toString',
    'hasOwnProperty',
  ),
  fc.integer({ min: 1000, max: 100_000 }).map((n) => 'x'.repeat(n)),
);

/** Hostile numbers: non-finite, huge, tiny, negative zero, past 2^53. */
export const hostileNumber: fc.Arbitrary<number> = fc.oneof(
  fc.constantFrom(
    NaN,
    Infinity,
    -Infinity,
    -0,
    1e308,
    -1e308,
    Number.MAX_VALUE,
    Number.MIN_VALUE,
    2 ** 53 + 2,
    -(2 ** 63),
    2 ** 31,
    0.1 + 0.2,
  ),
  fc.double(),
);

/** A value to put where something else was. */
export const hostileValue: fc.Arbitrary<unknown> = fc.oneof(
  hostileNumber,
  hostileString,
  fc.constantFrom(null, true, false, [], {}, [1, 2], [1, 2, 3, 4, 5], { interpolation: 'linear', stops: [] }),
  // Markers that mutate() expands: a 10,000-level value would overflow fast-check's printing of a counterexample.
  fc.constantFrom(DEEP_ARRAY, DEEP_OBJECT),
  fc.constantFrom(...RESERVED).map((k) => JSON.parse(`{"${k}": {"polluted": true}}`) as unknown),
  fc.jsonValue({ maxDepth: 3 }),
);

/** One mutation, with the location it aims at chosen by `where`. */
export type Mutation =
  | { readonly kind: 'replace'; readonly where: number; readonly value: unknown }
  | { readonly kind: 'delete'; readonly where: number }
  | { readonly kind: 'add'; readonly where: number; readonly key: string; readonly value: unknown }
  | { readonly kind: 'duplicate'; readonly where: number };

export const mutationArb: fc.Arbitrary<Mutation> = fc.oneof(
  { weight: 5, arbitrary: fc.record({ kind: fc.constant('replace' as const), where: fc.nat(), value: hostileValue }) },
  { weight: 1, arbitrary: fc.record({ kind: fc.constant('delete' as const), where: fc.nat() }) },
  {
    weight: 2,
    arbitrary: fc.record({
      kind: fc.constant('add' as const),
      where: fc.nat(),
      key: fc.oneof(fc.constantFrom(...RESERVED), hostileString),
      value: hostileValue,
    }),
  },
  { weight: 1, arbitrary: fc.record({ kind: fc.constant('duplicate' as const), where: fc.nat() }) },
);

/** Applies mutations to a copy of `doc`; returns the result and the paths they changed. */
export function mutate(doc: unknown, mutations: readonly Mutation[]): { value: unknown; changed: Path[] } {
  let value = clone(doc);
  const changed: Path[] = [];
  for (const m of mutations) {
    const all = locations(value);
    if (m.kind === 'add') {
      const objects = all.filter((l) => typeof l.value === 'object' && l.value !== null && !Array.isArray(l.value));
      if (!objects.length) continue;
      const target = objects[m.where % objects.length];
      value = setAt(value, [...target.path, m.key], expand(m.value));
      changed.push([...target.path, m.key]);
      continue;
    }
    const target = all[m.where % all.length];
    if (m.kind === 'replace') {
      value = setAt(value, target.path, expand(m.value));
      changed.push(target.path);
    } else if (target.path.length > 0) {
      const parent = at(value, target.path.slice(0, -1));
      const key = target.path[target.path.length - 1];
      if (Array.isArray(parent) && typeof key === 'number') {
        if (m.kind === 'delete') parent.splice(key, 1);
        else parent.splice(key, 0, clone(parent[key]));
      } else if (typeof parent === 'object' && parent !== null && m.kind === 'delete')
        delete (parent as Record<string, unknown>)[key];
      changed.push(target.path.slice(0, -1));
    }
  }
  return { value, changed };
}
