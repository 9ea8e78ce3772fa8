// Reserved keys are found in JSON text however they are spelled (the text scan that
// skips the walk for ordinary documents must not miss escaped ones).
import { describe, expect, it } from 'vitest';
import { parseDocument } from '../../src/graph/parseDocument';

describe('reserved keys in JSON text', () => {
  it('are refused plain and spelled with \\u escapes, at their path', () => {
    for (const key of ['"__proto__"', '"__pro\\u0074o__"', '"\\u0063onstructor"', '"prototyp\\u0065"']) {
      const text = `{"format":"texgraph/1","nodes":[{"id":"a","type":"t","position":[0,0],"params":{${key}:1}}],"edges":[]}`;
      const r = parseDocument(text);
      expect(r.ok, key).toBe(false);
      expect(r.diagnostics.filter((d) => d.code === 'reserved-key').map((d) => d.jsonPath?.slice(0, 4))).toEqual([
        ['nodes', 0, 'params', JSON.parse(key)],
      ]);
    }
  });

  it('leave ordinary documents alone', () => {
    const r = parseDocument(
      '{"format":"texgraph/1","nodes":[{"id":"a","type":"t","position":[0,0],"params":{"x":1},"label":"a constructor of prototypes"}],"edges":[]}',
    );
    expect(r.diagnostics.filter((d) => d.code === 'reserved-key')).toEqual([]);
  });
});
