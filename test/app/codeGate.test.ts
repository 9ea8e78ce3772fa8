// The code gate: while it holds, a target whose program would contain a code node's
// function gets no source (so nothing reaches a GPU driver) and an error naming the code
// node; targets without code nodes compile exactly as without the gate; released, the
// code targets compile to GLSL the reference compiler accepts. codeNodesOf finds code
// nodes at any depth, in group definitions with and without instances.
import { describe, expect, it } from 'vitest';
import { CODE_NOT_RUN, CodeGate } from '../../src/app/CodeGate';
import { codeNodesOf } from '../../src/app/codeNodes';
import { compile } from '../../src/compiler/compile';
import type { GraphDocument, GroupDefinition, NodeInstance } from '../../src/graph/types';
import { validateGlsl } from '../../src/node/glslang';
import { requireGlslang } from '../support/requireTools';

const CODE = 'vec4 tint(float x) {\n  return vec4(x * 0.123456, x, 1.0 - x, 1.0);\n}';
const node = (id: string, type: string, extra: Partial<NodeInstance> = {}): NodeInstance => ({
  id,
  type,
  position: [0, 0],
  params: {},
  ...extra,
});

/** noise -> code "tint" -> output.color; a second noise feeds nothing. */
function doc(): GraphDocument {
  return {
    format: 'texgraph/1',
    nodes: [
      node('noise', 'noise/perlin3'),
      node('lonely', 'noise/perlin3'),
      node('c1', 'code', { code: CODE, label: 'Tint' }),
      node('output1', 'output/surface'),
    ],
    edges: [
      { id: 'e1', from: { node: 'noise', port: 'out' }, to: { node: 'c1', port: 'x' } },
      { id: 'e2', from: { node: 'c1', port: 'out' }, to: { node: 'output1', port: 'color' } },
    ],
    groups: {},
  };
}

describe('CodeGate', () => {
  it('holds back every target that needs the code node and none that does not', () => {
    const gate = new CodeGate();
    gate.hold();
    const d = doc();
    for (const target of [{ kind: 'output' } as const, { kind: 'node', node: 'c1' } as const]) {
      const r = gate.compiler.compile(d, { target });
      expect(r.source).toBe('');
      expect(r.diagnostics.every((x) => x.code === CODE_NOT_RUN && x.severity === 'error')).toBe(true);
      expect(r.diagnostics.map((x) => x.node)).toContain('c1');
    }
    // the surface's own preview also says which code node it waits for
    const out = gate.compiler.compile(d, { target: { kind: 'node', node: 'output1' } });
    expect(out.diagnostics.map((x) => x.node).sort()).toEqual(['c1', 'output1']);
    // a library node upstream of the code node is not held back: the same result as without the gate
    const noise = gate.compiler.compile(d, { target: { kind: 'node', node: 'noise' } });
    expect(noise.source).toBe(compile(d, { target: { kind: 'node', node: 'noise' } }).source);
    expect(noise.source).not.toContain('0.123456');
    expect(gate.refused).toBe(3);
  });

  it('released, the code targets compile to valid GLSL with the code in them', () => {
    requireGlslang();
    const gate = new CodeGate();
    gate.hold();
    gate.release();
    const r = gate.compiler.compile(doc(), { target: { kind: 'output' } });
    expect(r.diagnostics.filter((x) => x.severity === 'error')).toEqual([]);
    expect(r.source).toContain('0.123456');
    expect(validateGlsl(r.source).ok).toBe(true);
  });

  it('holds back code inside a group, at the instance path', () => {
    const inner: GroupDefinition = {
      id: 'G',
      name: 'Tinted',
      inputs: [],
      outputs: [{ name: 'y', type: 'vec4' }],
      nodes: [node('n', 'noise/perlin3'), node('c', 'code', { code: CODE }), node('o', 'group/output')],
      edges: [
        { id: 'a', from: { node: 'n', port: 'out' }, to: { node: 'c', port: 'x' } },
        { id: 'b', from: { node: 'c', port: 'out' }, to: { node: 'o', port: 'y' } },
      ],
    };
    const d: GraphDocument = {
      format: 'texgraph/1',
      nodes: [node('g1', 'group', { group: 'G' }), node('output1', 'output/surface')],
      edges: [{ id: 'e', from: { node: 'g1', port: 'y' }, to: { node: 'output1', port: 'color' } }],
      groups: { G: inner },
    };
    expect(compile(d).diagnostics.filter((x) => x.severity === 'error')).toEqual([]);
    const gate = new CodeGate();
    gate.hold();
    const r = gate.compiler.compile(d, { target: { kind: 'output' } });
    expect(r.source).toBe('');
    expect(r.diagnostics[0]).toMatchObject({ code: CODE_NOT_RUN, node: 'c' });
    const n = gate.compiler.compile(d, { target: { kind: 'node', node: 'n', path: ['g1'] } });
    expect(n.source).not.toBe('');
  });
});

describe('codeNodesOf', () => {
  it('finds code nodes at the root, in nested groups (with the first path that shows them) and in unused definitions', () => {
    const def = (id: string, nodes: NodeInstance[]): GroupDefinition => ({
      id,
      name: id.toUpperCase(),
      inputs: [],
      outputs: [],
      nodes,
      edges: [],
    });
    const d: GraphDocument = {
      format: 'texgraph/1',
      nodes: [node('c0', 'code', { code: CODE, label: 'Mine' }), node('outer1', 'group', { group: 'outer' })],
      edges: [],
      groups: {
        outer: def('outer', [node('inner1', 'group', { group: 'inner' })]),
        inner: def('inner', [node('deep', 'code', { code: CODE })]),
        unused: def('unused', [node('hidden', 'code', { code: CODE })]),
      },
    };
    expect(codeNodesOf(d)).toEqual([
      { scope: { kind: 'root' }, node: 'c0', label: 'Mine', path: [], code: CODE },
      {
        scope: { kind: 'group', id: 'inner' },
        node: 'deep',
        label: 'deep (in group INNER)',
        path: ['outer1', 'inner1'],
        code: CODE,
      },
      {
        scope: { kind: 'group', id: 'unused' },
        node: 'hidden',
        label: 'hidden (in group UNUSED)',
        path: null,
        code: CODE,
      },
    ]);
    expect(codeNodesOf({ nodes: [node('x', 'noise/perlin3')] })).toEqual([]);
  });
});
