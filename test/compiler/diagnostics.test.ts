// Each kind of compile error, reported as a Diagnostic naming the node, port, group path
// and JSON path it concerns, with no source emitted.
import { describe, expect, it } from 'vitest';
import { compile } from '../../src/compiler/compile';
import type { CompileOptions } from '../../src/compiler/types';
import type { GraphDocument } from '../../src/graph/types';
import { codeNode, doc, edge, group, node } from './docs';

const F = 'float f(float x) { return x; }';
const at = (n: string): CompileOptions => ({ target: { kind: 'node', node: n } });

function only(d: GraphDocument, options: CompileOptions = {}) {
  const r = compile(d, options);
  expect(r.source).toBe('');
  expect(r.uniforms).toEqual([]);
  return r.diagnostics;
}

describe('diagnostics', () => {
  it('unknown node type', () => {
    expect(only(doc([node('x', 'noise/nonexistent')]), at('x'))).toMatchObject([
      { severity: 'error', code: 'unknown-node-type', node: 'x', path: [], jsonPath: ['nodes', 0, 'type'] },
    ]);
  });

  it('edge into a missing input', () => {
    const d = doc([codeNode('a', F), codeNode('b', F)], [edge('a.out', 'b.nope')]);
    expect(only(d, at('b'))).toMatchObject([
      { code: 'missing-port', node: 'b', port: 'nope', jsonPath: ['edges', 0, 'to'] },
    ]);
  });

  it('edge from a missing output', () => {
    const d = doc([codeNode('a', F), codeNode('b', F)], [edge('a.gone', 'b.x')]);
    expect(only(d, at('b'))).toMatchObject([
      { code: 'missing-port', node: 'a', port: 'gone', jsonPath: ['edges', 0, 'from'] },
    ]);
  });

  it('edge into a parameter-only input', () => {
    const ramp =
      'vec4 f(float t, vec4 r_colors[16], float r_positions[16], int r_count, int r_mode) { return r_colors[0]; }';
    const d = doc([codeNode('a', F), codeNode('ramp', ramp)], [edge('a.out', 'ramp.r')]);
    expect(only(d, at('ramp'))).toMatchObject([
      { code: 'not-connectable', node: 'ramp', port: 'r', jsonPath: ['edges', 0, 'to'] },
    ]);
  });

  it('cycle, naming every node on it in order', () => {
    const d = doc(
      [codeNode('a', F), codeNode('b', F), codeNode('c', F)],
      [edge('a.out', 'b.x'), edge('b.out', 'c.x'), edge('c.out', 'a.x')],
    );
    const diagnostics = only(d, at('c'));
    expect(diagnostics.map((x) => [x.code, x.node])).toEqual([
      ['cycle', 'a'],
      ['cycle', 'b'],
      ['cycle', 'c'],
    ]);
    expect(diagnostics[0].message).toContain('"a" -> "b" -> "c" -> "a"');
  });

  it('a cycle the target does not depend on is not reported', () => {
    const d = doc([codeNode('a', F), codeNode('b', F), codeNode('t', F)], [edge('a.out', 'b.x'), edge('b.out', 'a.x')]);
    expect(compile(d, at('t')).diagnostics).toEqual([]);
  });

  it('input fed twice and edges to missing nodes', () => {
    const d = doc(
      [codeNode('a', F), codeNode('b', F)],
      [edge('a.out', 'b.x', 'e1'), edge('a.out', 'b.x', 'e2'), edge('ghost.out', 'b.x', 'e3')],
    );
    const codes = only(d, at('b')).map((x) => `${x.code}@${JSON.stringify(x.jsonPath)}`);
    expect(codes).toContain('duplicate-input@["edges",1]');
    expect(codes).toContain('missing-node@["edges",2,"from","node"]');
  });

  it('duplicate node ids', () => {
    expect(only(doc([codeNode('a', F), codeNode('a', F)]), at('a'))).toMatchObject([
      { code: 'duplicate-id', node: 'a', jsonPath: ['nodes', 1, 'id'] },
    ]);
  });

  it('no Output node, or two', () => {
    expect(only(doc([codeNode('a', F)]))).toMatchObject([{ code: 'missing-output' }]);
    expect(only(doc([node('o1', 'output/surface'), node('o2', 'output/surface')]))).toMatchObject([
      { code: 'multiple-outputs' },
    ]);
  });

  it('unknown target node, port or path', () => {
    expect(only(doc([codeNode('a', F)]), at('zzz'))).toMatchObject([{ code: 'unknown-target', node: 'zzz' }]);
    expect(only(doc([codeNode('a', F)]), { target: { kind: 'node', node: 'a', port: 'nope' } })).toMatchObject([
      { code: 'unknown-target', node: 'a', port: 'nope' },
    ]);
    expect(only(doc([codeNode('a', F)]), { target: { kind: 'node', node: 'x', path: ['a'] } })).toMatchObject([
      { code: 'unknown-target', node: 'a' },
    ]);
  });

  it('a setting value the definition does not offer', () => {
    expect(only(doc([node('f', 'fractal/fbm', { settings: { basis: 'bogus' } })]), at('f'))).toMatchObject([
      { code: 'unknown-setting', node: 'f', jsonPath: ['nodes', 0, 'settings', 'basis'] },
    ]);
  });

  it('errors inside a group name the instance path and the JSON path inside the definition', () => {
    const G = group(
      'G',
      [],
      [{ name: 'y', type: 'float' }],
      [node('bad', 'nope/nope'), node('out', 'group/output')],
      [edge('bad.out', 'out.y')],
    );
    const d = doc([node('inst', 'group', { group: 'G' }), node('o', 'output/surface')], [edge('inst.y', 'o.color')], {
      G,
    });
    expect(only(d)).toMatchObject([
      { code: 'unknown-node-type', node: 'bad', path: ['inst'], jsonPath: ['groups', 'G', 'nodes', 0, 'type'] },
    ]);
  });

  it('a group port of a type nodes cannot carry', () => {
    const G = group('G', [{ name: 'm', type: 'mat3' as never }], [], [], []);
    expect(only(doc([node('inst', 'group', { group: 'G' })], [], { G }), at('inst'))[0]).toMatchObject({
      code: 'unknown-type',
      node: 'inst',
      port: 'm',
    });
  });
});
