import { describe, expect, it } from 'vitest';
import { lineAndColumn, locateJsonError, parseJsonText } from '../../src/graph/parseJsonText';

describe('locateJsonError', () => {
  it('accepts what JSON.parse accepts', () => {
    for (const text of [
      '{}',
      '[]',
      ' 1 ',
      '"a\\u00e9\\n"',
      '{"a":[1,-2.5e+3,true,false,null,{"b":{}}]}',
      '-0',
      '0.5E-2',
    ]) {
      expect(() => JSON.parse(text)).not.toThrow();
      expect(locateJsonError(text)).toBeNull();
    }
  });

  it.each([
    ['{"a":1,}', 7, 'trailing comma'],
    ['[1,]', 3, 'trailing comma'],
    ["{'a':1}", 1, 'double quotes'],
    ['{"a" 1}', 5, "expected ':'"],
    ['[1 2]', 3, "expected ',' or ']'"],
    ['{"a":1} x', 8, 'after the end of the JSON value'],
    ['"a\nb"', 2, 'control character'],
    ['"\\x"', 1, 'bad escape'],
    ['[01]', 2, "expected ',' or ']'"],
    ['[1.]', 2, 'must be followed by digits'],
    ['[tru]', 1, 'expected a value'],
  ])('locates the error in %j at offset %i', (text, offset, words) => {
    expect(() => JSON.parse(text)).toThrow();
    const found = locateJsonError(text);
    expect(found?.offset).toBe(offset);
    expect(found?.message).toContain(words);
  });

  it.each(['{', '{"a":', '{"a":[1,2', '"abc', '[tru', '-', '{"a"', '[1.'])(
    'reports %j as truncated at its end',
    (text) => {
      const found = locateJsonError(text);
      expect(found?.offset).toBe(text.length);
      expect(found?.message).toContain('truncated');
    },
  );

  it('names the unclosed bracket', () => {
    expect(locateJsonError('{\n  "a": [1,\n')?.message).toContain("']' to close the array opened at line 2, column 8");
  });

  it('handles deep nesting without recursion', () => {
    const deep = '['.repeat(100_000) + ']'.repeat(100_000);
    expect(locateJsonError(deep)).toBeNull();
    expect(locateJsonError(deep.slice(0, -1))?.offset).toBe(deep.length - 1);
  });
});

describe('parseJsonText', () => {
  it('parses valid text and skips a byte-order mark', () => {
    expect(parseJsonText('\uFEFF{"a":1}')).toEqual({ ok: true, value: { a: 1 } });
  });

  it('turns a syntax error into a diagnostic with line and column', () => {
    const r = parseJsonText('{\n"a": nope}');
    expect(r.ok).toBe(false);
    if (r.ok) return;
    expect(r.diagnostic).toMatchObject({ severity: 'error', code: 'json-syntax', line: 2, jsonPath: [] });
    expect(r.diagnostic.message).toMatch(/^JSON syntax error at line 2, column 6 \(offset 7\): expected a value/);
  });

  it('computes 1-based lines and columns', () => {
    expect(lineAndColumn('ab\ncd\n', 0)).toEqual({ line: 1, column: 1 });
    expect(lineAndColumn('ab\ncd\n', 4)).toEqual({ line: 2, column: 2 });
    expect(lineAndColumn('ab\ncd\n', 6)).toEqual({ line: 3, column: 1 });
  });
});
