// Unknown node types kept as placeholders (parseDocument's keepUnknown): the file opens,
// the nodes stay exactly as read, saving writes them back, and nothing else is relaxed.
import { describe, expect, it } from 'vitest';
import { parseDocument } from '../../src/graph/parseDocument';
import type { GraphDocument } from '../../src/graph/types';
import { fakeResolver } from './fakeResolver';
import { doc, edge, node } from './builders';

const future = node('fut', 'noise/gabor', {
  position: [10, 20],
  label: 'From a newer library',
  params: { scale: 3, mode: 'fancy', ramp: { interpolation: 'smooth', stops: [{ pos: 0.5, color: [1, 0, 0, 1] }] } },
  settings: { basis: 'wavelet' },
});
const graph = doc(
  [node('pos', 'input/position'), future, node('noise', 'noise/perlin3'), node('out', 'output/surface')],
  [
    edge('e1', 'pos', 'out', 'fut', 'p'),
    edge('e2', 'fut', 'out', 'noise', 'scale'),
    edge('e3', 'pos', 'out', 'noise', 'p'),
  ],
  {
    G: {
      id: 'G',
      name: 'inner',
      inputs: [],
      outputs: [{ name: 'y', type: 'float' }],
      nodes: [node('x', 'plugin/thing', { params: { k: [1, 2] } }), node('o', 'group/output')],
      edges: [edge('g1', 'x', 'whatever', 'o', 'y')],
    },
  },
);

describe('parseDocument keepUnknown', () => {
  it('refuses unknown node types without it', () => {
    const r = parseDocument(JSON.stringify(graph), { resolvePorts: fakeResolver });
    expect(r.ok).toBe(false);
    const unknown = r.diagnostics.filter((d) => d.code === 'unknown-node-type');
    expect(unknown.map((d) => [d.severity, d.node, d.jsonPath])).toEqual([
      ['error', 'fut', ['nodes', 1, 'type']],
      ['error', 'x', ['groups', 'G', 'nodes', 0, 'type']],
    ]);
  });

  it('keeps them as placeholders with warnings naming them, in every scope', () => {
    const r = parseDocument(JSON.stringify(graph), { resolvePorts: fakeResolver, keepUnknown: true });
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.placeholders).toEqual([
      { scope: { kind: 'root' }, node: 'fut' },
      { scope: { kind: 'group', id: 'G' }, node: 'x' },
    ]);
    const warnings = r.diagnostics.filter((d) => d.code === 'unknown-node-type');
    expect(warnings.every((d) => d.severity === 'warning')).toBe(true);
    expect(warnings[0].message).toMatch(
      /^nodes\[1\]\.type: node "fut" has unknown type "noise\/gabor": kept as a placeholder/,
    );
    expect(r.diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
  });

  it('keeps the node, its params, settings and wires exactly, so a save writes them back', () => {
    const r = parseDocument(JSON.stringify(graph), { resolvePorts: fakeResolver, keepUnknown: true });
    if (!r.ok) throw new Error('did not open');
    expect(r.doc.nodes[1]).toEqual(future);
    expect(r.doc.edges).toEqual(graph.edges);
    expect(r.doc.groups.G).toEqual(graph.groups.G);
    // Saved and opened again: the same document, the same placeholders.
    const saved = JSON.stringify(r.doc);
    const again = parseDocument(saved, { resolvePorts: fakeResolver, keepUnknown: true });
    expect(again.ok && again.doc).toEqual(r.doc);
    expect(again.ok && again.placeholders).toEqual(r.placeholders);
  });

  it('relaxes nothing else: a known node with a wrong wire is still an error', () => {
    const broken: GraphDocument = { ...graph, edges: [...graph.edges, edge('e4', 'pos', 'nope', 'noise', 'p')] };
    const r = parseDocument(JSON.stringify(broken), { resolvePorts: fakeResolver, keepUnknown: true });
    expect(r.ok).toBe(false);
    expect(r.diagnostics.filter((d) => d.severity === 'error').map((d) => d.code)).toEqual(
      expect.arrayContaining(['multiple-inputs', 'missing-port']),
    );
  });

  it('still refuses files of a newer format, and a broken file, whatever the option', () => {
    const newer = parseDocument(JSON.stringify({ ...graph, format: 'texgraph/2' }), {
      resolvePorts: fakeResolver,
      keepUnknown: true,
    });
    expect(newer.ok).toBe(false);
    expect(newer.diagnostics).toEqual([expect.objectContaining({ code: 'format-newer', jsonPath: ['format'] })]);
    const truncated = parseDocument(JSON.stringify(graph).slice(0, 200), {
      resolvePorts: fakeResolver,
      keepUnknown: true,
    });
    expect(truncated.ok).toBe(false);
    expect(truncated.diagnostics[0].code).toBe('json-syntax');
  });
});
