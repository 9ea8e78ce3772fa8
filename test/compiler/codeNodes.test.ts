// Code nodes: ports from the entry function's signature, user functions renamed to
// generated names, and every construct other than function definitions rejected with
// its line in the node's code.
import { describe, expect, it } from 'vitest';
import { compile } from '../../src/compiler/compile';
import { resolvePorts } from '../../src/compiler/resolvePorts';
import { validateGlsl } from '../../src/node/glslang';
import { codeNode, doc, edge, errorsOf, node } from './docs';

const SHADE = `// a comment mentioning helper
float helper(float x) {
    return x * 2.0;
}
float helper(vec2 v) { return v.x + v.y; }
vec3 shade(vec3 p, float k, out float m, out vec2 uv) {
    m = helper(k);
    uv = p.xy;
    return p * helper(k) + vec3(helper(p.xy));
}
`;

const target = (n: string, port?: string) => ({
  target: { kind: 'node' as const, node: n, ...(port ? { port } : {}) },
});

describe('code node ports', () => {
  it('come from the last function: in params are inputs, out params and the return value outputs', () => {
    const d = doc([codeNode('c', SHADE)]);
    const r = resolvePorts(d.nodes[0], d, { kind: 'root' });
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.ports.inputs.map((p) => `${p.name}:${p.type}`)).toEqual(['p:vec3', 'k:float']);
    expect(r.ports.outputs.map((p) => `${p.name}:${p.type}`)).toEqual(['out:vec3', 'm:float', 'uv:vec2']);
  });

  it('a void entry point has only its out parameters as outputs', () => {
    const d = doc([codeNode('c', 'void f(in float a, out vec4 color) { color = vec4(a); }')]);
    const r = resolvePorts(d.nodes[0], d, { kind: 'root' });
    expect(r.ok && r.ports.outputs.map((p) => p.name)).toEqual(['color']);
  });
});

describe('code node emission', () => {
  it('renames every function the code defines, declarations and calls, and the result validates', () => {
    const d = doc([codeNode('myNode', SHADE, { k: 0.5 })]);
    for (const port of ['out', 'm', 'uv']) {
      const r = compile(d, target('myNode', port));
      expect(errorsOf(r)).toEqual([]);
      const code = r.source.slice(r.source.indexOf('float c0_0'));
      expect(code).not.toMatch(/\bhelper\s*\(/);
      expect(code).not.toMatch(/\bshade\s*\(/);
      expect(r.source).toMatch(/vec3 c0_1\(vec3 p, float k, out float m, out vec2 uv\)/);
      expect(r.source).toContain('m = c0_0(k);');
      expect(r.source).toContain('vec3(c0_0(p.xy))');
      expect(r.source).toMatch(/float c0_0\(vec2 v\)/);
      expect(r.source).not.toContain('myNode');
      expect(validateGlsl(r.source).ok).toBe(true);
    }
  });

  it('keeps the code line for line, so source line start + n - 1 is line n of the code', () => {
    const r = compile(doc([codeNode('c', SHADE)]), target('c'));
    const range = r.nodeLines.find((l) => l.kind === 'code' && l.node === 'c');
    expect(range).toBeDefined();
    const lines = r.source.split('\n');
    const codeLines = SHADE.split('\n');
    // Line 3 of the code is "    return x * 2.0;".
    expect(lines[range!.start - 1 + 2]).toBe(codeLines[2]);
    expect(range!.end - range!.start + 1).toBe(codeLines.length - 1);
  });

  it('two code nodes with the same text share one copy; different texts get different names', () => {
    const a = 'float f(float x) { return x + 1.0; }';
    const b = 'float f(float x) { return x + 2.0; }';
    const d = doc(
      [
        codeNode('x', a),
        codeNode('y', a),
        codeNode('z', b),
        codeNode('sum', 'float s(float p, float q, float r) { return p + q + r; }'),
      ],
      [edge('x.out', 'sum.p'), edge('y.out', 'sum.q'), edge('z.out', 'sum.r')],
    );
    const r = compile(d, target('sum'));
    expect(errorsOf(r)).toEqual([]);
    expect(r.source.match(/return x \+ 1\.0/g)).toHaveLength(1);
    expect(r.source.match(/return x \+ 2\.0/g)).toHaveLength(1);
    expect(
      r.nodeLines
        .filter((l) => l.kind === 'code')
        .map((l) => l.node)
        .sort(),
    ).toEqual(['sum', 'x', 'y', 'z']);
    expect(validateGlsl(r.source).ok).toBe(true);
  });

  it('may call library functions, which are emitted for it', () => {
    const r = compile(doc([codeNode('c', 'float f(vec3 p) { return perlin3(p * 4.0) * 0.5 + 0.5; }')]), target('c'));
    expect(errorsOf(r)).toEqual([]);
    expect(r.source).toMatch(/float perlin3\(vec3 p\)/);
    expect(validateGlsl(r.source).ok).toBe(true);
  });

  it('genType code is emitted for the connected type', () => {
    const d = doc(
      [
        codeNode('v', 'vec3 v() { return vec3(1.0, 2.0, 3.0); }'),
        codeNode('t', 'genType twice(genType x) { return x * 2.0; }'),
      ],
      [edge('v.out', 't.x')],
    );
    const r = compile(d, target('t'));
    expect(errorsOf(r)).toEqual([]);
    expect(r.outputType).toBe('vec3');
    expect(r.source).toMatch(/vec3 c\d_0\(vec3 x\)/);
    expect(validateGlsl(r.source).ok).toBe(true);
  });

  it('parameters become uniforms named by position, never by the user identifier', () => {
    const r = compile(
      doc([codeNode('c', 'float f(float secretName, vec3 other) { return secretName + other.x; }', { secretName: 2 })]),
      target('c'),
    );
    expect(r.uniforms.map((u) => [u.name, u.type, u.param, u.value])).toEqual([
      ['u_n0_i0', 'float', 'secretName', 2],
      ['u_n0_i1', 'vec3', 'other', [0, 0, 0]],
    ]);
  });
});

describe('forbidden constructs in code nodes', () => {
  const fn = 'float f(float x) { return x; }';
  const cases: [string, string, number][] = [
    ['preprocessor directive', `${fn}\n#define TWO 2.0\n`, 2],
    ['#version', `#version 300 es\n${fn}`, 1],
    ['global variable', `float g;\n${fn}`, 1],
    ['global constant', `\nconst float K = 1.0;\n${fn}`, 2],
    ['uniform', `${fn}\n\nuniform float u;\n`, 3],
    ['precision statement', `precision mediump float;\n${fn}`, 1],
    ['struct declaration', `${fn}\nstruct S { float a; };\n`, 2],
    ['function prototype', `float g(float y);\n${fn}`, 1],
    ['interface block', `uniform B { float b; };\n${fn}`, 1],
    ['shader input', `in vec3 q;\n${fn}`, 1],
    ['main', `${fn}\nvoid main() {}\n`, 2],
  ];
  for (const [what, code, line] of cases) {
    it(`rejects a ${what} at line ${line}`, () => {
      const r = compile(doc([codeNode('c', code)]), target('c'));
      expect(r.source).toBe('');
      const d = r.diagnostics.find((x) => x.code === 'code-forbidden');
      expect(d, JSON.stringify(r.diagnostics)).toBeDefined();
      expect(d).toMatchObject({ severity: 'error', node: 'c', line, jsonPath: ['nodes', 0, 'code'] });
    });
  }

  it('reports a syntax error with its line', () => {
    const r = compile(doc([codeNode('c', 'float f(float x) {\n  return x +;\n}')]), target('c'));
    expect(r.diagnostics).toMatchObject([{ code: 'code-syntax', node: 'c', line: 2 }]);
  });

  it('reports code without functions', () => {
    const r = compile(doc([codeNode('c', '// nothing here\n')]), target('c'));
    expect(errorsOf(r)).toEqual(['code-empty:c']);
  });

  it('rejects inout parameters and types a node cannot carry', () => {
    expect(errorsOf(compile(doc([codeNode('c', 'float f(inout float x) { return x; }')]), target('c')))).toEqual([
      'unsupported-qualifier:c',
    ]);
    expect(errorsOf(compile(doc([codeNode('c', 'float f(mat3 m) { return m[0][0]; }')]), target('c')))).toEqual([
      'unknown-type:c',
    ]);
    expect(errorsOf(compile(doc([codeNode('c', 'mat3 f(float x) { return mat3(x); }')]), target('c')))).toEqual([
      'unknown-type:c',
    ]);
  });

  it('an error in a node the target does not need does not stop the compile', () => {
    const d = doc([codeNode('bad', '#define X\nfloat f() { return 1.0; }'), node('a', 'math/add')]);
    expect(errorsOf(compile(d, target('a')))).toEqual([]);
  });
});
