import { describe, expect, it } from 'vitest';
import { applyOperation } from '../../src/graph/applyOperation';
import type { Operation } from '../../src/graph/operation';
import type { GraphDocument, GroupDefinition } from '../../src/graph/types';
import { groupScope, ROOT } from '../../src/graph/scopeGraph';
import { fakeResolver } from './fakeResolver';
import { doc, edge, node, noiseGraph } from './builders';

/** Applies an op that must succeed, checks its inverse restores the input, and returns the new document. */
function apply(d: GraphDocument, op: Operation): GraphDocument {
  const r = applyOperation(d, op, { resolvePorts: fakeResolver });
  if (!r.ok) throw new Error(r.error.message);
  let back = r.doc;
  for (const inv of r.inverse) {
    const u = applyOperation(back, inv);
    if (!u.ok) throw new Error(`inverse failed: ${u.error.message}`);
    back = u.doc;
  }
  expect(back).toEqual(d);
  return r.doc;
}

function refuse(d: GraphDocument, op: Operation, code: string): string {
  const r = applyOperation(d, op);
  expect(r.ok).toBe(false);
  if (r.ok) return '';
  expect(r.error.code).toBe(code);
  return r.error.message;
}

describe('node operations', () => {
  it('addNode inserts at the end or at an index', () => {
    const d = noiseGraph();
    const a = apply(d, { kind: 'addNode', scope: ROOT, node: node('v', 'input/value') });
    expect(a.nodes.map((n) => n.id)).toEqual(['pos', 'noise', 'ramp', 'out', 'v']);
    const b = apply(d, { kind: 'addNode', scope: ROOT, node: node('v', 'input/value'), index: 1 });
    expect(b.nodes.map((n) => n.id)).toEqual(['pos', 'v', 'noise', 'ramp', 'out']);
    expect(d.nodes).toHaveLength(4);
  });

  it('addNode refuses duplicate, invalid and reserved ids and malformed nodes', () => {
    const d = noiseGraph();
    expect(refuse(d, { kind: 'addNode', scope: ROOT, node: node('noise', 'input/value') }, 'duplicate-id')).toContain(
      '"noise" is already used',
    );
    refuse(d, { kind: 'addNode', scope: ROOT, node: node('a b', 'input/value') }, 'invalid-id');
    refuse(
      d,
      { kind: 'addNode', scope: ROOT, node: { ...node('x', 'input/value'), position: [NaN, 0] } },
      'invalid-node',
    );
    refuse(d, { kind: 'addNode', scope: ROOT, node: node('x', 'input/value'), index: 9 }, 'bad-index');
    refuse(d, { kind: 'addNode', scope: groupScope('nope'), node: node('x', 'input/value') }, 'missing-scope');
  });

  it('removeNode removes its edges and the inverse restores both in place', () => {
    const d = noiseGraph();
    const r = apply(d, { kind: 'removeNode', scope: ROOT, node: 'noise' });
    expect(r.nodes.map((n) => n.id)).toEqual(['pos', 'ramp', 'out']);
    expect(r.edges.map((e) => e.id)).toEqual(['e3']);
    refuse(d, { kind: 'removeNode', scope: ROOT, node: 'ghost' }, 'missing-node');
  });

  it('moveNode changes only the position', () => {
    const d = noiseGraph();
    const r = apply(d, { kind: 'moveNode', scope: ROOT, node: 'ramp', position: [7, -3] });
    expect(r.nodes[2]).toEqual({ ...d.nodes[2], position: [7, -3] });
    expect(r.nodes[1]).toBe(d.nodes[1]);
    refuse(d, { kind: 'moveNode', scope: ROOT, node: 'ramp', position: [Infinity, 0] }, 'invalid-value');
  });

  it('replaceNode swaps a whole node with the same id', () => {
    const d = noiseGraph();
    const r = apply(d, { kind: 'replaceNode', scope: ROOT, node: node('noise', 'noise/perlin3', { label: 'x' }) });
    expect(r.nodes[1]).toEqual(node('noise', 'noise/perlin3', { label: 'x' }));
  });
});

describe('edge operations', () => {
  it('connect adds an edge into a free input', () => {
    const d = apply(noiseGraph(), { kind: 'addNode', scope: ROOT, node: node('v', 'input/value') });
    const r = apply(d, { kind: 'connect', scope: ROOT, edge: edge('e4', 'v', 'out', 'out', 'displacement') });
    expect(r.edges.map((e) => e.id)).toEqual(['e1', 'e2', 'e3', 'e4']);
  });

  it('connect replaces the edge already into that input, and the inverse restores it', () => {
    const d = apply(noiseGraph(), { kind: 'addNode', scope: ROOT, node: node('v', 'input/value') });
    const r = apply(d, { kind: 'connect', scope: ROOT, edge: edge('e9', 'v', 'out', 'ramp', 't') });
    expect(r.edges).toEqual([d.edges[0], edge('e9', 'v', 'out', 'ramp', 't'), d.edges[2]]);
  });

  it('connect refuses cycles, missing nodes and, with a resolver, bad ports and types', () => {
    const d = noiseGraph();
    expect(
      refuse(d, { kind: 'connect', scope: ROOT, edge: edge('e9', 'ramp', 'out', 'noise', 'scale') }, 'cycle'),
    ).toContain('cycle');
    refuse(d, { kind: 'connect', scope: ROOT, edge: edge('e9', 'ghost', 'out', 'noise', 'scale') }, 'invalid-edge');
    refuse(d, { kind: 'connect', scope: ROOT, edge: edge('e1', 'pos', 'out', 'ramp', 't') }, 'invalid-edge');
    const typed = (e: ReturnType<typeof edge>) =>
      applyOperation(d, { kind: 'connect', scope: ROOT, edge: e }, { resolvePorts: fakeResolver });
    const noPort = typed(edge('e9', 'pos', 'out', 'noise', 'q'));
    expect(!noPort.ok && noPort.error.message).toContain('has no input "q"');
    const param = typed(edge('e9', 'pos', 'out', 'ramp', 'ramp'));
    expect(!param.ok && param.error.message).toContain('is a parameter');
  });

  it('addEdge inserts exactly, even a second wire into an input', () => {
    const d = noiseGraph();
    const r = apply(d, { kind: 'addEdge', scope: ROOT, edge: edge('e0', 'pos', 'out', 'ramp', 't'), index: 0 });
    expect(r.edges.map((e) => e.id)).toEqual(['e0', 'e1', 'e2', 'e3']);
  });

  it('disconnect removes an edge and its inverse puts it back in place', () => {
    const d = noiseGraph();
    const r = apply(d, { kind: 'disconnect', scope: ROOT, edge: 'e2' });
    expect(r.edges.map((e) => e.id)).toEqual(['e1', 'e3']);
    refuse(d, { kind: 'disconnect', scope: ROOT, edge: 'nope' }, 'missing-edge');
  });
});

describe('node properties', () => {
  it('setParam sets, replaces and clears values', () => {
    const d = noiseGraph();
    const a = apply(d, { kind: 'setParam', scope: ROOT, node: 'noise', name: 'scale', value: 8 });
    expect(a.nodes[1].params).toEqual({ scale: 8 });
    const b = apply(d, { kind: 'setParam', scope: ROOT, node: 'noise', name: 'scale' });
    expect(b.nodes[1].params).toEqual({});
    const c = apply(d, {
      kind: 'setParam',
      scope: ROOT,
      node: 'ramp',
      name: 'ramp',
      value: { interpolation: 'smooth', stops: [{ pos: 0, color: [1, 0, 0, 1] }] },
    });
    expect(c.nodes[2].params.ramp).toEqual({ interpolation: 'smooth', stops: [{ pos: 0, color: [1, 0, 0, 1] }] });
    refuse(d, { kind: 'setParam', scope: ROOT, node: 'noise', name: 'scale', value: NaN }, 'invalid-value');
    refuse(d, { kind: 'setParam', scope: ROOT, node: 'noise', name: '__proto__', value: 1 }, 'invalid-value');
  });

  it('setParam with a name inherited from Object.prototype stays a plain own value', () => {
    const d = noiseGraph();
    const r = apply(d, { kind: 'setParam', scope: ROOT, node: 'noise', name: 'toString', value: 2 });
    expect(Object.hasOwn(r.nodes[1].params, 'toString')).toBe(true);
    const cleared = apply(d, { kind: 'setParam', scope: ROOT, node: 'noise', name: 'toString' });
    expect(cleared.nodes[1].params).toEqual({ scale: 4 });
  });

  it('setSetting adds and removes settings; the field goes with the last one', () => {
    const d = noiseGraph();
    const a = apply(d, { kind: 'setSetting', scope: ROOT, node: 'noise', name: 'basis', value: 'simplex3' });
    expect(a.nodes[1].settings).toEqual({ basis: 'simplex3' });
    const b = apply(a, { kind: 'setSetting', scope: ROOT, node: 'noise', name: 'basis' });
    expect(b.nodes[1]).toEqual(d.nodes[1]);
    const empty = apply(d, { kind: 'replaceNode', scope: ROOT, node: { ...d.nodes[1], settings: {} } });
    apply(empty, { kind: 'setSetting', scope: ROOT, node: 'noise', name: 'basis', value: 'value3' });
  });

  it('setCode, relabel, recolour and setPreview set and clear their fields', () => {
    const d = noiseGraph();
    expect(
      apply(d, { kind: 'setCode', scope: ROOT, node: 'noise', code: 'float f(float x) { return x; }' }).nodes[1].code,
    ).toContain('float f');
    expect(apply(d, { kind: 'relabel', scope: ROOT, node: 'noise', label: '' }).nodes[1].label).toBe('');
    const coloured = apply(d, { kind: 'recolour', scope: ROOT, node: 'noise', color: '#a0b0c0' });
    expect(coloured.nodes[1].color).toBe('#a0b0c0');
    const plain = apply(coloured, { kind: 'recolour', scope: ROOT, node: 'noise' });
    expect('color' in plain.nodes[1]).toBe(false);
    expect(apply(d, { kind: 'setPreview', scope: ROOT, node: 'noise', preview: 'plot' }).nodes[1].preview).toBe('plot');
    refuse(d, { kind: 'recolour', scope: ROOT, node: 'noise', color: 'red' }, 'invalid-value');
  });
});

describe('group definitions and document properties', () => {
  const def: GroupDefinition = { id: 'g', name: 'G', inputs: [], outputs: [], nodes: [], edges: [] };

  it('addGroup and removeGroup', () => {
    const d = noiseGraph();
    const a = apply(d, { kind: 'addGroup', group: def });
    expect(a.groups.g).toBe(def);
    apply(a, { kind: 'removeGroup', group: 'g' });
    refuse(a, { kind: 'addGroup', group: def }, 'duplicate-id');
    refuse(d, { kind: 'removeGroup', group: 'g' }, 'missing-group');
  });

  it('removeGroup refuses a definition still in use, naming the users', () => {
    const d = doc([node('inst', 'group', { group: 'g' })], [], { g: def });
    expect(refuse(d, { kind: 'removeGroup', group: 'g' }, 'group-in-use')).toContain('node "inst" in the root graph');
  });

  it('renameGroup, setView and rename', () => {
    const d = doc([], [], { g: def });
    expect(apply(d, { kind: 'renameGroup', group: 'g', name: 'Marble' }).groups.g.name).toBe('Marble');
    expect(apply(d, { kind: 'setView', view: { x: 1, y: 2, zoom: 3 } }).view).toEqual({ x: 1, y: 2, zoom: 3 });
    expect(apply(d, { kind: 'rename', name: 'wood' }).name).toBe('wood');
    refuse(d, { kind: 'setView', view: { x: 1, y: 2, zoom: 0 } }, 'invalid-value');
  });

  it('operations address nodes inside group definitions', () => {
    const d = doc([], [], { g: { ...def, nodes: [node('a', 'input/value'), node('b', 'math/add')] } });
    const r = apply(d, { kind: 'connect', scope: groupScope('g'), edge: edge('x', 'a', 'out', 'b', 'a') });
    expect(r.groups.g.edges).toEqual([edge('x', 'a', 'out', 'b', 'a')]);
    expect(r.edges).toEqual([]);
  });

  it('malformed operations are error values, not exceptions', () => {
    const d = noiseGraph();
    const bogus = [
      { kind: 'explode' },
      { kind: 'moveNode', scope: ROOT, node: 'noise', position: null },
      { kind: 'connect', scope: ROOT, edge: null },
      { kind: 'addNode', scope: ROOT, node: 5 },
      {},
    ];
    for (const op of bogus) {
      const r = applyOperation(d, op as unknown as Operation);
      expect(r.ok).toBe(false);
      if (!r.ok) expect(r.error.message.length).toBeGreaterThan(10);
    }
  });
});
