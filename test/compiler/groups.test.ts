// Group definitions: one GLSL function per definition, called once per instance; nested
// definitions emitted before their users; inner parameters shared by instances,
// unconnected instance inputs per instance; targets inside groups through probes.
import { describe, expect, it } from 'vitest';
import { compile } from '../../src/compiler/compile';
import type { GroupDefinition, NodeInstance } from '../../src/graph/types';
import { validateGlsl } from '../../src/node/glslang';
import { codeNode, doc, edge, errorsOf, group, node } from './docs';

/** G(x: float) -> y: x + b, with the inner add's b = 0.25. */
const G = group(
  'G',
  [{ name: 'x', type: 'float', default: 1 }],
  [{ name: 'y', type: 'float' }],
  [node('in', 'group/input'), node('add', 'math/add', { params: { b: 0.25 } }), node('out', 'group/output')],
  [edge('in.x', 'add.a'), edge('add.out', 'out.y')],
);

/** A definition that wraps one instance of `inner` (float -> float) and adds 1. */
function wrapper(id: string, inner: string): GroupDefinition {
  return group(
    id,
    [{ name: 'x', type: 'float' }],
    [{ name: 'y', type: 'float' }],
    [
      node('in', 'group/input'),
      node('inst', 'group', { group: inner }),
      node('plus', 'math/add', { params: { b: 1 } }),
      node('out', 'group/output'),
    ],
    [edge('in.x', 'inst.x'), edge('inst.y', 'plus.a'), edge('plus.out', 'out.y')],
  );
}

const count = (text: string, re: RegExp) => (text.match(re) ?? []).length;

describe('group functions', () => {
  it('one function per definition, one call per instance', () => {
    const nodes: NodeInstance[] = [
      node('g1', 'group', { group: 'G' }),
      node('g2', 'group', { group: 'G' }),
      node('g3', 'group', { group: 'G' }),
      node('o', 'output/surface'),
    ];
    const d = doc(nodes, [edge('g1.y', 'g2.x'), edge('g2.y', 'g3.x'), edge('g3.y', 'o.color')], { G });
    const r = compile(d);
    expect(errorsOf(r)).toEqual([]);
    expect(count(r.source, /^void g0\(/gm)).toBe(1);
    expect(count(r.source, /^\s+g0\(/gm)).toBe(3);
    expect(r.source).toContain('void g0(in float i0, out float o0)');
    expect(validateGlsl(r.source).ok, r.source).toBe(true);
  });

  it('inner parameters are uniforms of the definition, shared by its instances', () => {
    const d = doc(
      [
        node('g1', 'group', { group: 'G' }),
        node('g2', 'group', { group: 'G' }),
        codeNode('sum', 'float s(float a, float b) { return a + b; }'),
        node('o', 'output/surface'),
      ],
      [edge('g1.y', 'sum.a'), edge('g2.y', 'sum.b'), edge('sum.out', 'o.color')],
      { G },
    );
    const r = compile(d);
    const inner = r.uniforms.filter((u) => u.group === 'G');
    expect(inner).toHaveLength(1);
    expect(inner[0]).toMatchObject({ type: 'float', node: 'add', param: 'b', value: 0.25 });
    expect(inner[0].name).toMatch(/^u_g0_n\d+_b$/);
  });

  it('unconnected instance inputs are per-instance uniforms with the instance value or the interface default', () => {
    const d = doc(
      [
        node('g1', 'group', { group: 'G', params: { x: 3 } }),
        node('g2', 'group', { group: 'G' }),
        codeNode('sum', 'float s(float a, float b) { return a + b; }'),
        node('o', 'output/surface'),
      ],
      [edge('g1.y', 'sum.a'), edge('g2.y', 'sum.b'), edge('sum.out', 'o.color')],
      { G },
    );
    const r = compile(d);
    const perInstance = r.uniforms.filter((u) => u.group === undefined && (u.node === 'g1' || u.node === 'g2'));
    expect(perInstance.map((u) => [u.node, u.param, u.value]).sort()).toEqual([
      ['g1', 'x', 3],
      ['g2', 'x', 1],
    ]);
    expect(perInstance.every((u) => /^u_n\d+_i0$/.test(u.name))).toBe(true);
  });

  it('nests three deep: each definition once, defined before it is called', () => {
    const d = doc(
      [
        node('top', 'group', { group: 'C' }),
        node('side', 'group', { group: 'A' }),
        codeNode('sum', 'float s(float a, float b) { return a + b; }'),
        node('o', 'output/surface'),
      ],
      [edge('top.y', 'sum.a'), edge('side.y', 'sum.b'), edge('sum.out', 'o.color')],
      { A: G, B: wrapper('B', 'A'), C: wrapper('C', 'B') },
    );
    const r = compile(d);
    expect(errorsOf(r)).toEqual([]);
    const defs = [...r.source.matchAll(/^void (g\d+)\(/gm)].map((m) => m[1]);
    expect(defs.sort()).toEqual(['g0', 'g1', 'g2']);
    for (const name of defs) {
      const definedAt = r.source.indexOf(`void ${name}(`);
      const firstCall = r.source.search(new RegExp(`^\\s+${name}\\(`, 'm'));
      expect(firstCall).toBeGreaterThan(definedAt);
    }
    // A is used inside B and in the root: still one function.
    expect(count(r.source, /^void g0\(/gm)).toBe(1);
    expect(validateGlsl(r.source).ok, r.source).toBe(true);
    const groupRanges = r.nodeLines.filter((l) => l.kind === 'group');
    expect(groupRanges).toHaveLength(3);
  });

  it('previews a node inside nested groups through probe functions', () => {
    const d = doc([node('top', 'group', { group: 'C' }), node('o', 'output/surface')], [edge('top.y', 'o.color')], {
      A: G,
      B: wrapper('B', 'A'),
      C: wrapper('C', 'B'),
    });
    const r = compile(d, { target: { kind: 'node', node: 'add', path: ['top', 'inst', 'inst'] } });
    expect(errorsOf(r)).toEqual([]);
    expect(r.outputType).toBe('float');
    expect(count(r.source, /^void g\d+_probe\(/gm)).toBe(3);
    expect(validateGlsl(r.source).ok, r.source).toBe(true);
    const calls = r.nodeLines.filter((l) => l.kind === 'call' && l.node === 'add');
    expect(calls[0].path).toEqual(['top', 'inst', 'inst']);
  });

  it('reports a definition that contains itself', () => {
    const d = doc([node('g', 'group', { group: 'R' }), node('o', 'output/surface')], [edge('g.y', 'o.color')], {
      R: wrapper('R', 'S'),
      S: wrapper('S', 'R'),
    });
    const r = compile(d);
    expect(r.source).toBe('');
    expect(r.diagnostics.some((x) => x.code === 'group-recursion')).toBe(true);
  });

  it('reports instances of missing definitions and groups without a group/output', () => {
    expect(
      errorsOf(
        compile(doc([node('g', 'group', { group: 'nope' }), node('o', 'output/surface')], [edge('g.y', 'o.color')])),
      ),
    ).toContain('missing-group:g');
    const noOut = group('N', [], [{ name: 'y', type: 'float' }], [node('a', 'math/add')], []);
    const r = compile(
      doc([node('g', 'group', { group: 'N' }), node('o', 'output/surface')], [edge('g.y', 'o.color')], { N: noOut }),
    );
    expect(r.diagnostics.map((x) => x.code)).toContain('missing-group-output');
  });

  it('group/input and group/output are rejected in the root graph', () => {
    expect(errorsOf(compile(doc([node('i', 'group/input')]), { target: { kind: 'node', node: 'i' } }))).toEqual([
      'group-io-outside-group:i',
    ]);
  });
});
