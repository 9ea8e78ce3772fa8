import { describe, expect, it } from 'vitest';
import { applyOperation } from '../../src/graph/applyOperation';
import { parseDocument } from '../../src/graph/parseDocument';
import type { GraphDocument } from '../../src/graph/types';
import { groupScope, ROOT } from '../../src/graph/scopeGraph';
import { context, run, undo } from './applyWithFakePorts';
import { doc, edge, node, noiseGraph } from './builders';
import { sortedDocument } from './sortedDocument';

/** pos -> noise -> ramp -> out, plus a value node feeding the noise scale and the surface displacement. */
function graph(): GraphDocument {
  const d = noiseGraph();
  return {
    ...d,
    nodes: [...d.nodes, node('v', 'input/value', { position: [0, 100] })],
    edges: [...d.edges, edge('e4', 'v', 'out', 'noise', 'scale'), edge('e5', 'noise', 'out', 'out', 'displacement')],
  };
}

describe('group', () => {
  it('moves the nodes into a definition and wires the border through interface ports', () => {
    const d = graph();
    const { doc: g } = run(d, {
      kind: 'group',
      scope: ROOT,
      nodes: ['noise', 'ramp'],
      group: 'marble',
      instance: 'm',
      name: 'Marble',
    });
    expect(g.nodes.map((n) => n.id)).toEqual(['pos', 'm', 'out', 'v']);
    const inst = g.nodes[1];
    expect(inst).toEqual({ id: 'm', type: 'group', group: 'marble', position: [300, 0], params: {} });
    const def = g.groups.marble;
    expect(def.name).toBe('Marble');
    // Named after the inner ports they lead to / come from; one output per inner source.
    expect(def.inputs).toEqual([
      { name: 'p', type: 'vec3' },
      { name: 'scale', type: 'float', default: 4 },
    ]);
    expect(def.outputs).toEqual([
      { name: 'out', type: 'vec4' },
      { name: 'out_2', type: 'float' },
    ]);
    // Inner positions and objects are kept.
    expect(def.nodes.slice(1, 3)).toEqual([d.nodes[1], d.nodes[2]]);
    expect(def.nodes[0].type).toBe('group/input');
    expect(def.nodes[3].type).toBe('group/output');
    // Crossing wires keep their ids outside.
    expect(g.edges).toEqual([
      edge('e1', 'pos', 'out', 'm', 'p'),
      edge('e3', 'm', 'out', 'out', 'color'),
      edge('e4', 'v', 'out', 'm', 'scale'),
      edge('e5', 'm', 'out_2', 'out', 'displacement'),
    ]);
    expect(def.edges.map((e) => [e.from.node, e.from.port, e.to.node, e.to.port])).toEqual([
      ['noise', 'out', 'ramp', 't'],
      ['input', 'p', 'noise', 'p'],
      ['input', 'scale', 'noise', 'scale'],
      ['ramp', 'out', 'output', 'out'],
      ['noise', 'out', 'output', 'out_2'],
    ]);
    // The result is a valid document under the same checks.
    const parsed = parseDocument(g, context);
    expect(parsed.diagnostics).toEqual([]);
  });

  it('shares one interface output between several outside wires from the same inner port', () => {
    const d = doc(
      [node('v', 'input/value'), node('a', 'math/add'), node('b', 'math/add'), node('c', 'math/add')],
      [edge('e1', 'v', 'out', 'a', 'a'), edge('e2', 'a', 'out', 'b', 'a'), edge('e3', 'a', 'out', 'c', 'b')],
    );
    const { doc: g } = run(d, { kind: 'group', scope: ROOT, nodes: ['v', 'a'], instance: 'G' });
    const def = Object.values(g.groups)[0];
    expect(def.inputs).toEqual([]);
    expect(def.outputs).toEqual([{ name: 'out', type: 'float' }]);
    expect(g.edges).toEqual([edge('e2', 'G', 'out', 'b', 'a'), edge('e3', 'G', 'out', 'c', 'b')]);
  });

  it('its inverse restores the document exactly', () => {
    const d = graph();
    const { doc: g, inverse } = run(d, { kind: 'group', scope: ROOT, nodes: ['ramp', 'noise'] });
    expect(undo(g, inverse)).toEqual(d);
  });

  it('refuses without a resolver, with an empty or unknown selection, and for the output node', () => {
    const d = graph();
    const codes = [
      applyOperation(d, { kind: 'group', scope: ROOT, nodes: ['noise'] }),
      applyOperation(d, { kind: 'group', scope: ROOT, nodes: [] }, context),
      applyOperation(d, { kind: 'group', scope: ROOT, nodes: ['noise', 'ghost'] }, context),
      applyOperation(d, { kind: 'group', scope: ROOT, nodes: ['noise', 'out'] }, context),
      applyOperation(d, { kind: 'group', scope: ROOT, nodes: ['noise'], instance: 'ramp' }, context),
    ].map((r) => (r.ok ? 'ok' : r.error.code));
    expect(codes).toEqual(['needs-ports', 'empty-selection', 'missing-node', 'not-groupable', 'duplicate-id']);
  });

  it('groups inside a group definition (nesting)', () => {
    const d = graph();
    const outer = run(d, { kind: 'group', scope: ROOT, nodes: ['noise', 'ramp'], group: 'outer', instance: 'o' }).doc;
    const nested = run(outer, {
      kind: 'group',
      scope: groupScope('outer'),
      nodes: ['ramp'],
      group: 'inner',
      instance: 'i',
    });
    expect(nested.doc.groups.outer.nodes.map((n) => n.id)).toEqual(['input', 'noise', 'i', 'output']);
    expect(parseDocument(nested.doc, context).diagnostics).toEqual([]);
    expect(undo(nested.doc, nested.inverse)).toEqual(outer);
  });
});

describe('ungroup', () => {
  it('group then ungroup restores the nodes and wires and drops the unused definition', () => {
    const d = graph();
    const { doc: g } = run(d, { kind: 'group', scope: ROOT, nodes: ['noise', 'ramp'] });
    const { doc: u } = run(g, { kind: 'ungroup', scope: ROOT, node: 'group1' });
    expect(u.groups).toEqual({});
    // Same nodes, wires, ids and positions; only list order may differ (see sortedDocument).
    expect(sortedDocument(u)).toEqual(sortedDocument(d));
  });

  it('restores list order too when the grouped nodes and their inner wires were last', () => {
    const d = doc(
      [
        node('v', 'input/value'),
        node('a', 'math/add', { position: [10, 20] }),
        node('b', 'math/add', { position: [30, 5] }),
      ],
      [edge('e1', 'v', 'out', 'a', 'a'), edge('e2', 'a', 'out', 'b', 'a')],
    );
    const { doc: g } = run(d, { kind: 'group', scope: ROOT, nodes: ['a', 'b'] });
    expect(run(g, { kind: 'ungroup', scope: ROOT, node: 'group1' }).doc).toEqual(d);
  });

  it('inner nodes follow a moved instance', () => {
    const d = graph();
    const { doc: g } = run(d, { kind: 'group', scope: ROOT, nodes: ['noise', 'ramp'], instance: 'm' });
    const moved = run(g, { kind: 'moveNode', scope: ROOT, node: 'm', position: [300, 50] }).doc;
    const u = run(moved, { kind: 'ungroup', scope: ROOT, node: 'm' }).doc;
    expect(u.nodes.find((n) => n.id === 'noise')?.position).toEqual([200, 50]);
    expect(u.nodes.find((n) => n.id === 'ramp')?.position).toEqual([400, 50]);
  });

  it('keeps a definition other instances use, renames clashing ids and hands instance values to inner inputs', () => {
    const def = {
      id: 'g',
      name: 'G',
      inputs: [{ name: 'a', type: 'float' as const, default: 0.5 }],
      outputs: [{ name: 'out', type: 'float' as const }],
      nodes: [node('in', 'group/input'), node('add', 'math/add'), node('out', 'group/output')],
      edges: [edge('x1', 'in', 'a', 'add', 'a'), edge('x2', 'add', 'out', 'out', 'out')],
    };
    const d = doc(
      [
        node('add', 'math/add'),
        node('g1', 'group', { group: 'g', params: { a: 2 } }),
        node('g2', 'group', { group: 'g' }),
        node('out', 'output/surface'),
      ],
      [edge('x1', 'g1', 'out', 'out', 'displacement')],
      { g: def },
    );
    const r = run(d, { kind: 'ungroup', scope: ROOT, node: 'g1' });
    expect(r.doc.groups.g).toBe(def);
    expect(r.doc.nodes.map((n) => n.id)).toEqual(['add', 'add_1', 'g2', 'out']);
    expect(r.doc.nodes[1].params).toEqual({ a: 2 });
    expect(r.doc.edges).toEqual([edge('x1', 'add_1', 'out', 'out', 'displacement')]);
    expect(undo(r.doc, r.inverse)).toEqual(d);
    const second = run(d, { kind: 'ungroup', scope: ROOT, node: 'g2' }).doc;
    expect(second.nodes.find((n) => n.id === 'add_1')?.params).toEqual({ a: 0.5 });
  });

  it('joins a wire that passes straight through the group', () => {
    const def = {
      id: 'g',
      name: 'G',
      inputs: [{ name: 'a', type: 'float' as const }],
      outputs: [{ name: 'b', type: 'float' as const }],
      nodes: [node('in', 'group/input'), node('out', 'group/output')],
      edges: [edge('x', 'in', 'a', 'out', 'b')],
    };
    const d = doc(
      [node('v', 'input/value'), node('g', 'group', { group: 'g' }), node('s', 'output/surface')],
      [edge('e1', 'v', 'out', 'g', 'a'), edge('e2', 'g', 'b', 's', 'displacement')],
      { g: def },
    );
    const r = run(d, { kind: 'ungroup', scope: ROOT, node: 'g' });
    expect(r.doc.edges).toEqual([edge('e2', 'v', 'out', 's', 'displacement')]);
    expect(undo(r.doc, r.inverse)).toEqual(d);
  });

  it('refuses nodes that are not group instances', () => {
    const r = applyOperation(graph(), { kind: 'ungroup', scope: ROOT, node: 'noise' });
    expect(!r.ok && r.error.code).toBe('not-a-group');
  });
});

describe('group: selections that would depend on themselves', () => {
  it('refuses a selection with an outside node between its members, naming it', () => {
    const r = applyOperation(graph(), { kind: 'group', scope: ROOT, nodes: ['pos', 'ramp'] }, context);
    expect(r.ok).toBe(false);
    if (r.ok) return;
    expect(r.error.code).toBe('cycle');
    expect(r.error.message).toContain('"noise"');
  });
});
