import { describe, expect, it } from 'vitest';
import { parseDocument } from '../../src/graph/parseDocument';
import type { Operation } from '../../src/graph/operation';
import type { GraphDocument } from '../../src/graph/types';
import { ROOT } from '../../src/graph/scopeGraph';
import { context, run as apply } from './applyWithFakePorts';
import { doc, edge, node } from './builders';
import { sortedDocument } from './sortedDocument';

const run = (d: GraphDocument, op: Operation): GraphDocument => apply(d, op).doc;

/** One position feeding two noises (as the octaves of a harmonic series) summed, and a value feeding both scales. */
function octaves(): GraphDocument {
  return doc(
    [
      node('pos', 'input/position'),
      node('v', 'input/value'),
      node('n1', 'noise/perlin3', { params: { scale: 1 } }),
      node('n2', 'noise/perlin3', { params: { scale: 2 } }),
      node('sum', 'math/add'),
      node('out', 'output/surface'),
    ],
    [
      edge('e1', 'pos', 'out', 'n1', 'p'),
      edge('e2', 'pos', 'out', 'n2', 'p'),
      edge('e3', 'n1', 'out', 'sum', 'a'),
      edge('e4', 'n2', 'out', 'sum', 'b'),
      edge('e5', 'sum', 'out', 'out', 'displacement'),
      edge('e6', 'v', 'out', 'n2', 'scale'),
    ],
  );
}

describe('grouping: one interface input per outside output', () => {
  it('several inner inputs fed by the same output share one input, which keeps the wires inside', () => {
    const g = run(octaves(), { kind: 'group', scope: ROOT, nodes: ['n1', 'n2', 'sum'], group: 'turb', instance: 't' });
    const def = g.groups.turb;
    expect(def.inputs.map((p) => [p.name, p.type])).toEqual([
      ['p', 'vec3'],
      ['scale', 'float'],
    ]);
    expect(g.edges.filter((e) => e.to.node === 't').map((e) => [e.id, e.from.node, e.to.port])).toEqual([
      ['e1', 'pos', 'p'],
      ['e6', 'v', 'scale'],
    ]);
    const fromInput = def.edges.filter((e) => e.from.node === 'input').map((e) => [e.from.port, e.to.node, e.to.port]);
    expect(fromInput).toEqual([
      ['p', 'n1', 'p'],
      ['p', 'n2', 'p'],
      ['scale', 'n2', 'scale'],
    ]);
    // the second wire from the position keeps its id inside the group
    expect(def.edges.find((e) => e.to.node === 'n2' && e.to.port === 'p')?.id).toBe('e2');
    expect(parseDocument(g, context).diagnostics).toEqual([]);
  });

  it('ungrouping gives back every wire with its id', () => {
    const d = octaves();
    const g = run(d, { kind: 'group', scope: ROOT, nodes: ['n1', 'n2', 'sum'], group: 'turb', instance: 't' });
    const u = run(g, { kind: 'ungroup', scope: ROOT, node: 't' });
    expect(sortedDocument(u)).toEqual(sortedDocument(d));
  });

  it('inner inputs that take the output as different types get inputs of their own', () => {
    const d = doc(
      [
        node('pos', 'input/position'),
        node('n', 'noise/perlin3'),
        node('c', 'code', { code: 'float f(float x) { return x; }' }),
        node('out', 'output/surface'),
      ],
      [edge('e1', 'pos', 'out', 'n', 'p'), edge('e2', 'pos', 'out', 'c', 'x')],
    );
    const g = run(d, { kind: 'group', scope: ROOT, nodes: ['n', 'c'], group: 'k', instance: 'k1' });
    expect(g.groups.k.inputs.map((p) => [p.name, p.type])).toEqual([
      ['p', 'vec3'],
      ['x', 'float'],
    ]);
    expect(sortedDocument(run(g, { kind: 'ungroup', scope: ROOT, node: 'k1' }))).toEqual(sortedDocument(d));
  });
});
