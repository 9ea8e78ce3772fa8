// genType resolution (widest connected genType input, float when none) and the
// conversion table applied on edges, visible in the emitted source.
import { describe, expect, it } from 'vitest';
import { compile } from '../../src/compiler/compile';
import { validateGlsl } from '../../src/node/glslang';
import { codeNode, doc, edge, errorsOf, node } from './docs';

const SRC: Record<string, string> = {
  float: 'float s() { return 0.5; }',
  vec2: 'vec2 s() { return vec2(0.5); }',
  vec3: 'vec3 s() { return vec3(0.5); }',
  vec4: 'vec4 s() { return vec4(0.5); }',
  int: 'int s() { return 2; }',
  bool: 'bool s() { return true; }',
};
const atAdd = { target: { kind: 'node' as const, node: 'add' } };

describe('genType resolution', () => {
  it('is float when nothing is connected', () => {
    const r = compile(doc([node('add', 'math/add')]), atAdd);
    expect(r.outputType).toBe('float');
    expect(r.source).toContain('float add(float a, float b)');
    expect(r.uniforms.map((u) => u.type)).toEqual(['float', 'float']);
  });

  const widths = ['float', 'vec2', 'vec3', 'vec4'];
  for (const a of widths) {
    for (const b of [...widths, 'int', 'bool']) {
      const expected = widths[Math.max(widths.indexOf(a), Math.max(0, widths.indexOf(b)))];
      // The table has bool -> float but no bool -> vecN (int -> vecN splats through float).
      const impossible = b === 'bool' && a !== 'float';
      it(`${a} + ${b} -> ${impossible ? 'error' : expected}`, () => {
        const d = doc(
          [codeNode('sa', SRC[a]), codeNode('sb', SRC[b]), node('add', 'math/add')],
          [edge('sa.out', 'add.a'), edge('sb.out', 'add.b')],
        );
        const r = compile(d, atAdd);
        if (impossible) {
          expect(errorsOf(r)).toEqual(['impossible-conversion:add']);
          return;
        }
        expect(errorsOf(r)).toEqual([]);
        expect(r.outputType).toBe(expected);
        expect(r.source).toContain(`${expected} add(${expected} a, ${expected} b)`);
        expect(validateGlsl(r.source).ok, r.source).toBe(true);
      });
    }
  }

  it('one connected input sets the type of the unconnected one (its uniform)', () => {
    const r = compile(
      doc([codeNode('v', SRC.vec3), node('add', 'math/add', { params: { b: 2 } })], [edge('v.out', 'add.a')]),
      atAdd,
    );
    const b = r.uniforms.find((u) => u.param === 'b');
    expect(b).toMatchObject({ type: 'vec3', value: [2, 2, 2] });
  });

  it('propagates downstream: a chain of adds fed by a vec2 is vec2 throughout', () => {
    const d = doc(
      [codeNode('v', SRC.vec2), node('a1', 'math/add'), node('a2', 'math/add'), node('add', 'math/add')],
      [edge('v.out', 'a1.a'), edge('a1.out', 'a2.a'), edge('a2.out', 'add.b')],
    );
    const r = compile(d, atAdd);
    expect(r.outputType).toBe('vec2');
    expect(r.source.match(/vec2 add\(/g)).toHaveLength(1);
    expect(r.source).not.toContain('float add(');
  });
});

describe('conversions on edges', () => {
  // Each case: source type, destination type, the conversion the source must show for local L.
  const cases: [string, string, (l: string) => string][] = [
    ['float', 'vec3', (l) => `vec3(${l})`],
    ['vec4', 'float', (l) => `dot((${l}).xyz, vec3(1.0 / 3.0))`],
    ['vec2', 'float', (l) => `dot(${l}, vec2(0.5))`],
    ['vec4', 'vec2', (l) => `(${l}).xy`],
    ['vec2', 'vec3', (l) => `vec3(${l}, 0.0)`],
    ['vec3', 'vec4', (l) => `vec4(${l}, 1.0)`],
    ['int', 'float', (l) => `float(${l})`],
    ['float', 'int', (l) => `int(floor(${l}))`],
    ['bool', 'float', (l) => `(${l} ? 1.0 : 0.0)`],
    ['float', 'bool', (l) => `(${l} != 0.0)`],
    ['int', 'vec3', (l) => `vec3(float(${l}))`],
  ];
  for (const [from, to, expected] of cases) {
    it(`${from} -> ${to}`, () => {
      // Node ids sort as 'a' < 'b': the source is n0, the sink n1; a code source's output local is n0_o0.
      const d = doc(
        [codeNode('a', SRC[from]), codeNode('b', `float sink(${to} x) { return 1.0; }`)],
        [edge('a.out', 'b.x')],
      );
      const r = compile(d, { target: { kind: 'node', node: 'b' } });
      expect(errorsOf(r)).toEqual([]);
      expect(r.source).toContain(`c1_0(${expected('n0_o0')})`);
      expect(validateGlsl(r.source).ok, r.source).toBe(true);
    });
  }

  it('an edge no conversion covers is an error naming both ends', () => {
    const d = doc(
      [codeNode('a', SRC.bool), codeNode('b', 'float sink(vec3 x) { return x.x; }')],
      [edge('a.out', 'b.x', 'wire')],
    );
    const r = compile(d, { target: { kind: 'node', node: 'b' } });
    expect(r.source).toBe('');
    expect(r.diagnostics).toMatchObject([
      { code: 'impossible-conversion', node: 'b', port: 'x', jsonPath: ['edges', 0] },
    ]);
    expect(r.diagnostics[0].message).toContain('bool');
    expect(r.diagnostics[0].message).toContain('vec3');
  });

  it('the previewed value is converted to a colour with alpha 1', () => {
    const forType = (t: string) =>
      compile(doc([codeNode('a', SRC[t])]), { target: { kind: 'node', node: 'a' } }).source;
    expect(forType('float')).toContain('tg_fragColor = vec4(vec3(n0_o0), 1.0);');
    expect(forType('vec2')).toContain('tg_fragColor = vec4(n0_o0, 0.0, 1.0);');
    expect(forType('vec3')).toContain('tg_fragColor = vec4(n0_o0, 1.0);');
    expect(forType('vec4')).toContain('tg_fragColor = n0_o0;');
    expect(forType('int')).toContain('tg_fragColor = vec4(vec3(float(n0_o0)), 1.0);');
    expect(forType('bool')).toContain('tg_fragColor = vec4(vec3(n0_o0 ? 1.0 : 0.0), 1.0);');
  });
});
