// Same structure -> byte-identical source, whatever the order of the JSON arrays, the
// node positions, labels, colours and parameter values; structural edits change it.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { compile } from '../../src/compiler/compile';
import { uniformValues } from '../../src/compiler/uniformValues';
import type { Edge, GraphDocument, NodeInstance } from '../../src/graph/types';
import { codeNode, doc, edge, group, node } from './docs';

const G = group(
  'G',
  [{ name: 'x', type: 'float' }],
  [{ name: 'y', type: 'float' }],
  [node('i', 'group/input'), node('s', 'math/add', { params: { b: 0.5 } }), node('o', 'group/output')],
  [edge('i.x', 's.a'), edge('s.out', 'o.y')],
);

interface Kind {
  readonly make: (id: string) => NodeInstance;
  readonly inputs: readonly string[];
  readonly output: string;
}
const KINDS: readonly Kind[] = [
  { make: (id) => node(id, 'math/add'), inputs: ['a', 'b'], output: 'out' },
  { make: (id) => codeNode(id, 'float fa(float x, float y) { return x * y; }'), inputs: ['x', 'y'], output: 'out' },
  { make: (id) => codeNode(id, 'vec3 fb(vec3 p) { return p.zyx; }'), inputs: ['p'], output: 'out' },
  { make: (id) => node(id, 'group', { group: 'G' }), inputs: ['x'], output: 'y' },
];

/** A random DAG: node i may feed any later node; the last node feeds the output's colour. */
const graphArb = fc
  .uniqueArray(fc.stringMatching(/^[A-Za-z0-9_-]{1,8}$/), { minLength: 2, maxLength: 10 })
  .chain((ids) =>
    fc.tuple(
      fc.constant(ids),
      fc.array(fc.nat(KINDS.length - 1), { minLength: ids.length, maxLength: ids.length }),
      fc.array(fc.tuple(fc.nat(), fc.nat(), fc.boolean()), { minLength: 40, maxLength: 40 }),
    ),
  )
  .map(([ids, kinds, wiring]): GraphDocument => {
    const out = ids.find((id) => id === 'out') ? 'out_' : 'out';
    const nodes = ids.filter((id) => id !== out).map((id, i) => KINDS[kinds[i]].make(id));
    const kindOf = new Map(nodes.map((n, i) => [n.id, KINDS[kinds[i]]]));
    const edges: Edge[] = [];
    let w = 0;
    nodes.forEach((n, i) => {
      if (i === 0) return;
      for (const input of (kindOf.get(n.id) as Kind).inputs) {
        const [pick, , on] = wiring[w++ % wiring.length];
        if (!on) continue;
        const from = nodes[pick % i];
        edges.push(edge(`${from.id}.${(kindOf.get(from.id) as Kind).output}`, `${n.id}.${input}`, `e${edges.length}`));
      }
    });
    const last = nodes[nodes.length - 1];
    edges.push(edge(`${last.id}.${(kindOf.get(last.id) as Kind).output}`, `${out}.color`, 'ecolor'));
    return doc([...nodes, node(out, 'output/surface')], edges, { G });
  });

function permute<T>(items: readonly T[], keys: readonly number[]): T[] {
  return items
    .map((item, i) => [keys[i % keys.length] * 1000 + i, item] as const)
    .sort((a, b) => a[0] - b[0])
    .map(([, item]) => item);
}

const both = (d: GraphDocument) => [compile(d).source, compile(d, { stage: 'vertex' }).source];

describe('determinism', () => {
  it('shuffling nodes and edges gives byte-identical source', () => {
    fc.assert(
      fc.property(graphArb, fc.array(fc.nat(1000), { minLength: 1, maxLength: 30 }), (d, keys) => {
        const shuffled = { ...d, nodes: permute(d.nodes, keys), edges: permute(d.edges, [...keys].reverse()) };
        const [frag, vert] = both(d);
        expect(frag.length).toBeGreaterThan(0);
        expect(both(shuffled)).toEqual([frag, vert]);
      }),
      { numRuns: 100 },
    );
  });

  it('positions, labels, colours and parameter values change no source; the uniforms follow without recompiling', () => {
    fc.assert(
      fc.property(graphArb, fc.double({ min: -10, max: 10, noNaN: true }), fc.string(), (d, value, label) => {
        const edited: GraphDocument = {
          ...d,
          nodes: d.nodes.map((n, i) => ({
            ...n,
            position: [i * 37, -i] as const,
            label,
            color: '#123456',
            params: { a: value, b: value, x: value, y: value, color: [value, 0, 0, 1] },
          })),
          groups: { G: { ...G, nodes: G.nodes.map((n) => (n.id === 's' ? { ...n, params: { b: value } } : n)) } },
        };
        const before = compile(d);
        const after = compile(edited);
        expect(after.source).toBe(before.source);
        expect(both(edited)[1]).toBe(both(d)[1]);
        expect(uniformValues(edited, before)).toEqual(after.uniforms);
      }),
      { numRuns: 60 },
    );
  });

  it('inserting a node on the output wire changes the source', () => {
    fc.assert(
      fc.property(graphArb, (d) => {
        const wire = d.edges.find((e) => e.id === 'ecolor') as Edge;
        const inserted: GraphDocument = {
          ...d,
          nodes: [...d.nodes, node('zz-inserted', 'math/add')],
          edges: [
            ...d.edges.filter((e) => e !== wire),
            edge(`${wire.from.node}.${wire.from.port}`, 'zz-inserted.a', 'e-in'),
            edge('zz-inserted.out', `${wire.to.node}.color`, 'e-out'),
          ],
        };
        expect(compile(inserted).source).not.toBe(compile(d).source);
      }),
      { numRuns: 60 },
    );
  });

  it('disconnecting a wire the output depends on changes the source', () => {
    fc.assert(
      fc.property(graphArb, fc.nat(), (d, pick) => {
        const full = compile(d);
        const needed = new Set(
          full.nodeLines.filter((l) => l.kind === 'call' && l.path.length === 0).map((l) => l.node),
        );
        const candidates = d.edges.filter((e) => e.id === 'ecolor' || needed.has(e.to.node));
        const cut = candidates[pick % candidates.length];
        expect(compile({ ...d, edges: d.edges.filter((e) => e !== cut) }).source).not.toBe(full.source);
      }),
      { numRuns: 60 },
    );
  });

  it('changing a setting or a code node text changes the source', () => {
    const base = doc(
      [node('f', 'fractal/fbm'), codeNode('c', 'float f(float v) { return v; }'), node('o', 'output/surface')],
      [edge('f.out', 'c.v'), edge('c.out', 'o.color')],
    );
    const setting = {
      ...base,
      nodes: base.nodes.map((n) => (n.id === 'f' ? { ...n, settings: { basis: 'simplex3' } } : n)),
    };
    const code = {
      ...base,
      nodes: base.nodes.map((n) => (n.id === 'c' ? { ...n, code: 'float f(float v) { return -v; }' } : n)),
    };
    const sources = new Set([compile(base).source, compile(setting).source, compile(code).source]);
    expect(sources.size).toBe(3);
  });
});
