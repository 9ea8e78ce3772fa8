/**
 * Keys that must never become properties of a parsed document. JSON.parse keeps
 * "__proto__" as a plain own property, but code that later copies by assignment would
 * turn it into a prototype change, and valibot records silently drop these names; so
 * they are reported as errors instead.
 */
import type { Diagnostic } from './diagnostic';
import { atPath, type JsonPath } from './jsonPath';

/** Property names a document may not use (as ids, parameter names or anywhere else). */
export const RESERVED_KEYS: ReadonlySet<string> = new Set(['__proto__', 'constructor', 'prototype']);

/** Whether a name is reserved. */
export function isReservedKey(key: string): boolean {
  return RESERVED_KEYS.has(key);
}

interface Visit {
  readonly value: unknown;
  readonly key: string | number | null;
  readonly parent: Visit | null;
}

function pathOf(visit: Visit): JsonPath {
  const path: (string | number)[] = [];
  for (let v: Visit | null = visit; v !== null && v.key !== null; v = v.parent) path.push(v.key);
  return path.reverse();
}

/** Errors for every reserved key anywhere in a raw JSON value (iterative, paths built only when reporting; shared and cyclic objects are visited once). */
export function findReservedKeys(raw: unknown, limit = 100): Diagnostic[] {
  const out: Diagnostic[] = [];
  const seen = new Set<object>();
  const work: Visit[] = [{ value: raw, key: null, parent: null }];
  while (work.length > 0 && out.length < limit) {
    const visit = work.pop()!;
    const value = visit.value;
    if (typeof value !== 'object' || value === null || seen.has(value)) continue;
    seen.add(value);
    // Only objects can hold keys: primitives are not queued (a big document is mostly numbers and strings).
    if (Array.isArray(value)) {
      for (let i = value.length - 1; i >= 0; i--)
        if (isObject(value[i])) work.push({ value: value[i], key: i, parent: visit });
      continue;
    }
    const children: Visit[] = [];
    for (const key of Object.keys(value)) {
      if (isReservedKey(key)) {
        const jsonPath = [...pathOf(visit), key];
        out.push({
          severity: 'error',
          code: 'reserved-key',
          message: atPath(jsonPath, `"${key}" is a reserved name and cannot be used as a key: rename it`),
          jsonPath,
        });
        continue;
      }
      const child = (value as Record<string, unknown>)[key];
      if (isObject(child)) children.push({ value: child, key, parent: visit });
    }
    for (let i = children.length - 1; i >= 0; i--) work.push(children[i]);
  }
  return out;
}

function isObject(value: unknown): value is object {
  return typeof value === 'object' && value !== null;
}
