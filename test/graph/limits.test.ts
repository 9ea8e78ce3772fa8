// What bounds a hostile document's cost: messages that name a few items and a count, at
// most MAX_DIAGNOSTICS diagnostics, and a limit on group nesting.
import { describe, expect, it } from 'vitest';
import { MAX_DIAGNOSTICS, parseDocument } from '../../src/graph/parseDocument';
import { MAX_GROUP_DEPTH } from '../../src/graph/validateDocument';
import type { GroupDefinition } from '../../src/graph/types';
import { fakeResolver } from './fakeResolver';
import { doc, edge, node } from './builders';

const opts = { resolvePorts: fakeResolver };

/** Groups g0 > g1 > ... > g(depth-1), each holding the next. */
function nested(depth: number): Record<string, GroupDefinition> {
  const groups: Record<string, GroupDefinition> = {};
  for (let i = 0; i < depth; i++) {
    const inner = i + 1 < depth ? [node('inner', 'group', { group: `g${i + 1}` })] : [];
    groups[`g${i}`] = { id: `g${i}`, name: `level ${i}`, inputs: [], outputs: [], nodes: inner, edges: [] };
  }
  return groups;
}

describe('document limits', () => {
  it('names five extra output nodes and a count, not all of them, in each message', () => {
    const r = parseDocument(doc(Array.from({ length: 40 }, (_, i) => node(`o${i}`, 'output/surface'))), opts);
    const multiple = r.diagnostics.filter((d) => d.code === 'multiple-outputs');
    expect(multiple).toHaveLength(39);
    expect(multiple[0].message).toBe(
      'nodes[1]: the graph has 40 "output/surface" nodes (o0, o1, o2, o3, o4 and 35 more) but renders exactly one: remove node "o1" or the others',
    );
  });

  it('shortens a long cycle to its first nodes and its length', () => {
    const n = 30;
    const r = parseDocument(
      doc(
        Array.from({ length: n }, (_, i) => node(`n${i}`, 'math/add')),
        Array.from({ length: n }, (_, i) => edge(`e${i}`, `n${i}`, 'out', `n${(i + 1) % n}`, 'a')),
      ),
      opts,
    );
    const cycle = r.diagnostics.find((d) => d.code === 'cycle');
    expect(cycle?.message).toBe(
      'edges[29]: cycle in the root graph: n0 -> n1 -> n2 -> n3 -> n4 -> n5 -> n6 -> n7 -> n8 -> n9 -> ... (30 nodes) -> n0; a node cannot depend on its own output: remove one of the edges "e0", "e1", "e2", "e3", "e4" and 25 more',
    );
    // Short cycles are spelled out.
    const short = parseDocument(
      doc(
        [node('a', 'math/add'), node('b', 'math/add')],
        [edge('x', 'a', 'out', 'b', 'a'), edge('y', 'b', 'out', 'a', 'a')],
      ),
      opts,
    );
    expect(short.diagnostics.find((d) => d.code === 'cycle')?.message).toContain('a -> b -> a; ');
  });

  it(`returns at most ${MAX_DIAGNOSTICS} diagnostics, errors first, and says how many more there are`, () => {
    const n = 2500;
    const r = parseDocument(doc(Array.from({ length: n }, () => node('same', 'math/add'))), opts);
    expect(r.ok).toBe(false);
    expect(r.diagnostics).toHaveLength(MAX_DIAGNOSTICS);
    const last = r.diagnostics[MAX_DIAGNOSTICS - 1];
    // 2499 duplicate ids and the missing output warning: 2500 in all, 999 kept.
    expect(last).toMatchObject({ severity: 'error', code: 'more-problems', jsonPath: [] });
    expect(last.message).toBe(
      'document: 1501 more problems (1500 of them errors) are not listed; fix the ones above and open the file again to see the rest',
    );
    expect(r.diagnostics.slice(0, -1).every((d) => d.code === 'duplicate-node-id')).toBe(true);
  });

  it(`accepts groups nested ${MAX_GROUP_DEPTH} deep and refuses one level more, naming the outermost group`, () => {
    expect(parseDocument(doc([node('out', 'output/surface')], [], nested(MAX_GROUP_DEPTH)), opts).ok).toBe(true);
    const r = parseDocument(doc([node('out', 'output/surface')], [], nested(MAX_GROUP_DEPTH + 1)), opts);
    expect(r.ok).toBe(false);
    expect(r.diagnostics).toEqual([
      expect.objectContaining({
        code: 'group-too-deep',
        jsonPath: ['groups', 'g0'],
        message: `groups.g0: group "g0" nests groups ${MAX_GROUP_DEPTH + 1} levels deep, more than the ${MAX_GROUP_DEPTH} texgraph supports: ungroup some of the inner groups`,
      }),
    ]);
  });

  it('checks the depth of 10,000 nested groups without overflowing the stack', () => {
    const r = parseDocument(doc([node('out', 'output/surface')], [], nested(10_000)), opts);
    expect(r.diagnostics.map((d) => d.code)).toEqual(['group-too-deep']);
  });
});
