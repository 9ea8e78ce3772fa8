import { describe, expect, it } from 'vitest';
import type { Edge, GraphDocument, NodeInstance } from '../../../src/graph/types';
import { documentChange } from '../../../src/render/preview/documentChange';
import { targetAffected } from '../../../src/render/preview/targetAffected';

const node = (
  id: string,
  type: string,
  params: NodeInstance['params'] = {},
  extra: Partial<NodeInstance> = {},
): NodeInstance => ({
  id,
  type,
  position: [0, 0],
  params,
  ...extra,
});
const edge = (id: string, from: string, to: string, toPort = 'a'): Edge => ({
  id,
  from: { node: from, port: 'out' },
  to: { node: to, port: toPort },
});

// a -> b -> out.color ; c -> d (a side branch the output does not use)
const base: GraphDocument = {
  format: 'texgraph/1',
  nodes: [
    node('a', 'noise/perlin3', { scale: 2 }),
    node('b', 'math/add', { b: 0.5 }),
    node('c', 'math/add'),
    node('d', 'math/add'),
    node('out', 'output/surface'),
  ],
  edges: [edge('e1', 'a', 'b'), edge('e2', 'b', 'out', 'color'), edge('e3', 'c', 'd')],
  groups: {},
};
const withNodes = (doc: GraphDocument, f: (n: NodeInstance) => NodeInstance): GraphDocument => ({
  ...doc,
  nodes: doc.nodes.map(f),
});

describe('documentChange', () => {
  it('sees a parameter edit as parameters only', () => {
    const next = withNodes(base, (n) => (n.id === 'a' ? { ...n, params: { scale: 3 } } : n));
    const c = documentChange(base, next);
    expect(c.structural).toBe(false);
    expect(c.params).toBe(true);
    expect([...c.root.params]).toEqual(['a']);
  });

  it('ignores moves and labels', () => {
    const next = withNodes(base, (n) => (n.id === 'b' ? { ...n, position: [5, 5], label: 'x', color: '#ffffff' } : n));
    const c = documentChange(base, next);
    expect(c.structural || c.params).toBe(false);
  });

  it('treats code, settings, type, wires and value-shape changes as structural', () => {
    const code = documentChange(
      base,
      withNodes(base, (n) => (n.id === 'c' ? { ...n, code: 'float f() { return 1.0; }' } : n)),
    );
    expect([...code.root.structural]).toEqual(['c']);
    const settings = documentChange(
      base,
      withNodes(base, (n) => (n.id === 'a' ? { ...n, settings: { basis: 'value' } } : n)),
    );
    expect([...settings.root.structural]).toEqual(['a']);
    const shape = documentChange(
      base,
      withNodes(base, (n) => (n.id === 'b' ? { ...n, params: { b: [1, 2, 3] } } : n)),
    );
    expect([...shape.root.structural]).toEqual(['b']);
    const wire = documentChange(base, { ...base, edges: [...base.edges, edge('e4', 'c', 'b', 'b')] });
    expect([...wire.root.structural]).toEqual(['b']);
    const removed = documentChange(base, {
      ...base,
      nodes: base.nodes.filter((n) => n.id !== 'd'),
      edges: base.edges.filter((e) => e.id !== 'e3'),
    });
    expect([...removed.root.structural].sort()).toEqual(['d']);
  });

  it('marks everything new when there is no previous document', () => {
    const c = documentChange(null, base);
    expect(c.root.structural.size).toBe(base.nodes.length);
  });
});

describe('targetAffected', () => {
  it('recompiles only targets downstream of a structural change', () => {
    const next = withNodes(base, (n) => (n.id === 'c' ? { ...n, code: 'float f() { return 1.0; }' } : n));
    const c = documentChange(base, next);
    expect(targetAffected(next, c, { path: [], node: 'd' })).toBe(true);
    expect(targetAffected(next, c, { path: [], node: 'c' })).toBe(true);
    expect(targetAffected(next, c, { path: [], node: 'b' })).toBe(false);
    expect(targetAffected(next, c, { path: [], node: null })).toBe(false);
    const up = documentChange(
      base,
      withNodes(base, (n) => (n.id === 'a' ? { ...n, settings: { basis: 'value' } } : n)),
    );
    expect(targetAffected(base, up, { path: [], node: null })).toBe(true);
    expect(targetAffected(base, up, { path: [], node: 'd' })).toBe(false);
  });

  it('follows group paths: a change inside a definition affects targets through its instances', () => {
    const group = {
      id: 'G',
      name: 'G',
      inputs: [],
      outputs: [{ name: 'out', type: 'float' as const }],
      nodes: [node('gi', 'group/input'), node('x', 'math/add'), node('y', 'math/add'), node('go', 'group/output')],
      edges: [edge('g1', 'x', 'go', 'out')],
    };
    const doc: GraphDocument = {
      ...base,
      nodes: [...base.nodes, node('inst', 'group', {}, { group: 'G' })],
      edges: [...base.edges, edge('e5', 'inst', 'd', 'b')],
      groups: { G: group },
    };
    const inner = {
      ...group,
      nodes: group.nodes.map((n) => (n.id === 'y' ? { ...n, code: 'float g() { return 2.0; }' } : n)),
    };
    const next = { ...doc, groups: { G: inner } };
    const c = documentChange(doc, next);
    expect(c.groups.get('G')?.structural.has('y')).toBe(true);
    // The instance counts as restructured, so everything downstream of it recompiles.
    expect(targetAffected(next, c, { path: [], node: 'd' })).toBe(true);
    expect(targetAffected(next, c, { path: [], node: 'b' })).toBe(false);
    // Inside the group, only targets upstream-connected to y are affected.
    expect(targetAffected(next, c, { path: ['inst'], node: 'y' })).toBe(true);
    const param = { ...group, nodes: group.nodes.map((n) => (n.id === 'x' ? { ...n, params: { a: 1 } } : n)) };
    const pc = documentChange(doc, { ...doc, groups: { G: param } });
    expect(pc.structural).toBe(false);
    expect(pc.groups.get('G')?.params.has('x')).toBe(true);
  });
});
