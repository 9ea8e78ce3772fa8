// Pruning: only what the target depends on is emitted.
import { describe, expect, it } from 'vitest';
import { compile } from '../../src/compiler/compile';
import { codeNode, doc, edge, node } from './docs';

describe('pruning', () => {
  const d = doc(
    [
      codeNode('used', 'float usedFn() { return 0.25; }'),
      codeNode('unused', 'float unusedMarker() { return 0.5; }'),
      node('chain', 'math/add'),
      node('noise', 'noise/perlin3'),
      node('o', 'output/surface'),
    ],
    [edge('used.out', 'chain.a'), edge('unused.out', 'noise.p'), edge('chain.out', 'o.color')],
  );

  it('emits only nodes upstream of the output, with only their functions and uniforms', () => {
    const r = compile(d);
    expect(r.source).toContain('return 0.25;');
    expect(r.source).not.toContain('return 0.5;');
    expect(r.source).not.toMatch(/perlin3/);
    // The output's colour is wired, and its displacement belongs to the vertex stage.
    expect(new Set(r.uniforms.map((u) => u.node))).toEqual(new Set(['chain']));
    expect(compile(d, { stage: 'vertex' }).uniforms.map((u) => `${u.node}.${u.param}`)).toEqual(['o.displacement']);
    expect(new Set(r.nodeLines.filter((l) => l.kind === 'call').map((l) => l.node))).toEqual(
      new Set(['used', 'chain']),
    );
  });

  it('a node target emits its own upstream only', () => {
    const r = compile(d, { target: { kind: 'node', node: 'noise' } });
    expect(r.source).toContain('return 0.5;');
    expect(r.source).not.toContain('return 0.25;');
    expect(r.source).toMatch(/float perlin3\(vec3 p\)/);
    expect(r.source).not.toMatch(/\badd\(/);
  });

  it('the source of a preview does not change when an unrelated part of the graph does', () => {
    const before = compile(d, { target: { kind: 'node', node: 'noise' } }).source;
    const edited = doc(
      [...d.nodes, codeNode('extra', 'float extra() { return 9.0; }')],
      [...d.edges, edge('extra.out', 'chain.b')],
    );
    expect(compile(edited, { target: { kind: 'node', node: 'noise' } }).source).toBe(before);
    expect(compile(edited).source).not.toBe(compile(d).source);
  });
});
