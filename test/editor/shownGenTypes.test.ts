// The editor's port type labels for generic nodes agree with what the compiler types them as.
import { describe, expect, it } from 'vitest';
import { compile } from '../../src/compiler/compile';
import { layoutGraph } from '../../src/editor/layout';
import { shownGenType } from '../../src/editor/shownGenTypes';
import type { GraphDocument } from '../../src/graph/types';
import { codeNode, doc, edge, node } from '../compiler/docs';

const SRC: Record<string, string> = {
  float: 'float s() { return 0.5; }',
  vec2: 'vec2 s() { return vec2(0.5); }',
  vec3: 'vec3 s() { return vec3(0.5); }',
  vec4: 'vec4 s() { return vec4(0.5); }',
};

function shown(d: GraphDocument, id: string): string | null {
  return shownGenType(id, layoutGraph(d, d.nodes, d.edges), d.edges);
}
const compiled = (d: GraphDocument, id: string) => compile(d, { target: { kind: 'node', node: id } }).outputType;

describe('shown genType', () => {
  it('is float on a generic node with nothing wired, as the compiler types it', () => {
    const d = doc([node('add', 'math/add')]);
    expect(shown(d, 'add')).toBe('float');
    expect(compiled(d, 'add')).toBe('float');
  });

  it('is null on a node without genType ports', () => {
    const d = doc([node('p', 'input/position')]);
    expect(shown(d, 'p')).toBeNull();
  });

  for (const a of Object.keys(SRC))
    for (const b of Object.keys(SRC))
      it(`follows the widest input through a chain (${a} and ${b} into add, then into multiply)`, () => {
        const d = doc(
          [codeNode('sa', SRC[a]), codeNode('sb', SRC[b]), node('add', 'math/add'), node('mul', 'math/multiply')],
          [edge('sa.out', 'add.a'), edge('sb.out', 'add.b'), edge('add.out', 'mul.a')],
        );
        expect(shown(d, 'add')).toBe(compiled(d, 'add'));
        expect(shown(d, 'mul')).toBe(compiled(d, 'mul'));
      });

  it('takes a concrete port type from a library node upstream (position is vec3)', () => {
    const d = doc([node('p', 'input/position'), node('mul', 'math/multiply')], [edge('p.out', 'mul.a')]);
    expect(shown(d, 'mul')).toBe('vec3');
    expect(compiled(d, 'mul')).toBe('vec3');
  });
});
