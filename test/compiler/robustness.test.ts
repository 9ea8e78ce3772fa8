// Whatever the graph, compile() returns a value (never throws), and when it reports no
// error the source it gives is valid GLSL: random nodes (library, unknown, code in many
// shapes, groups, missing groups), random edges (to missing nodes and ports, cycles).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { compile } from '../../src/compiler/compile';
import type { Edge, GraphDocument, NodeInstance } from '../../src/graph/types';
import { libraryNodes } from '../../src/nodes/library';
import { validateGlsl } from '../../src/node/glslang';
import { codeNode, group, node } from './docs';

const CODE = [
  'float f(float x) { return x * 2.0; }',
  'vec3 g(vec3 p, float k, out float m) { m = k; return p * k; }',
  'genType h(genType v) { return abs(v); }',
  'bool b(float x) { return x > 0.5; }',
  'int i(float x) { return int(x); }',
  '#define X 1\nfloat f() { return 1.0; }',
  'float f( {',
  'uniform float u;\nfloat f() { return u; }',
  'float f(inout float x) { return x; }',
  'vec4 r(float t, vec4 c_colors[16], float c_positions[16], int c_count, int c_mode) { return c_colors[0] * t; }',
  '',
];
const TYPES = [...libraryNodes.map((d) => d.type).slice(0, 40), 'no/such-type', 'group', 'group/input', 'code'];
const PORTS = ['a', 'b', 'x', 'y', 'p', 'k', 'm', 'v', 't', 'c', 'out', 'color', 'displacement', 'value', 'nope'];

const G = group(
  'G',
  [{ name: 'x', type: 'float' }],
  [{ name: 'y', type: 'vec3' }],
  [node('i', 'group/input'), node('s', 'math/add'), node('o', 'group/output')],
  [
    { id: 'e1', from: { node: 'i', port: 'x' }, to: { node: 's', port: 'a' } },
    { id: 'e2', from: { node: 's', port: 'out' }, to: { node: 'o', port: 'y' } },
  ],
);

const docArb = fc
  .tuple(
    fc.array(fc.tuple(fc.nat(TYPES.length - 1), fc.nat(CODE.length - 1), fc.boolean()), { minLength: 1, maxLength: 8 }),
    fc.array(fc.tuple(fc.nat(9), fc.nat(PORTS.length - 1), fc.nat(9), fc.nat(PORTS.length - 1)), { maxLength: 14 }),
    fc.boolean(),
  )
  .map(([specs, wires, withOutput]): GraphDocument => {
    const nodes: NodeInstance[] = specs.map(([t, c, flag], i) => {
      const type = TYPES[t];
      if (type === 'code') return codeNode(`n${i}`, CODE[c]);
      if (type === 'group') return node(`n${i}`, 'group', { group: flag ? 'G' : 'missing' });
      return node(`n${i}`, type);
    });
    if (withOutput) nodes.push(node('n9', 'output/surface'));
    const edges: Edge[] = wires.map(([f, fp, t, tp], i) => ({
      id: `e${i}`,
      from: { node: `n${f}`, port: PORTS[fp] },
      to: { node: `n${t}`, port: PORTS[tp] },
    }));
    return { format: 'texgraph/1', nodes, edges, groups: { G } };
  });

describe('robustness', () => {
  it('never throws; no errors means the source validates', () => {
    let validated = 0;
    fc.assert(
      fc.property(docArb, fc.nat(9), (d, t) => {
        for (const options of [
          {},
          { stage: 'vertex' as const },
          { target: { kind: 'node' as const, node: `n${t}` } },
        ]) {
          const r = compile(d, options);
          const errors = r.diagnostics.filter((x) => x.severity === 'error');
          if (errors.length) {
            expect(r.source).toBe('');
            for (const e of errors) expect(e.message.length).toBeGreaterThan(10);
            continue;
          }
          const v = validateGlsl(r.source, options.stage === 'vertex' ? 'vert' : 'frag');
          expect(v.ok, `${v.log}\n${r.source}`).toBe(true);
          validated++;
        }
      }),
      { numRuns: 150 },
    );
    expect(validated).toBeGreaterThan(20);
  });
});
