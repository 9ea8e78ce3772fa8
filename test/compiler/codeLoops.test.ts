// Loops in code nodes must be counted for loops whose iterations (multiplied through
// nesting and calls) stay within MAX_LOOP_ITERATIONS; while, do-while and recursion are
// refused, each at its line, and what is accepted is valid GLSL.
import { describe, expect, it } from 'vitest';
import { MAX_LOOP_ITERATIONS } from '../../src/compiler/codeLoops';
import { compile } from '../../src/compiler/compile';
import { validateGlsl } from '../../src/node/glslang';
import { codeNode, doc, edge, node } from './docs';

function compileCode(code: string) {
  return compile(doc([codeNode('c', code), node('o', 'output/surface')], [edge('c.out', 'o.color')]));
}
const errors = (code: string) => compileCode(code).diagnostics.filter((d) => d.severity === 'error');

describe('loops a code node may use', () => {
  const accepted: Record<string, string> = {
    'literal bounds': 'float f() { float s = 0.0; for (int i = 0; i < 8; i++) { s += 1.0; } return s; }',
    'counting down, with break and continue':
      'float f() { float s = 0.0; for (int i = 10; i >= -5; i -= 3) { if (s > 2.0) break; if (i == 4) continue; s += 0.5; } return s; }',
    'const int bounds':
      'float f() { const int N = 16; const int START = 2; float s = 0.0; for (int i = START; i <= N; i += 2) { s += 1.0; } return s; }',
    "an array's length":
      'float f(float w[16]) { float arr[3] = float[3](1.0, 2.0, 3.0); float s = 0.0; for (int i = 0; i < arr.length(); i++) { s += arr[i]; } for (int j = 0; j < w.length(); ++j) { s += w[j]; } return s; }',
    [`nested up to ${MAX_LOOP_ITERATIONS}`]:
      'float f() { float s = 0.0; for (int i = 0; i < 32; i++) { for (int j = 0; j < 32; j++) { s += 0.001; } } return s; }',
    'a helper with a loop, called in a loop, within the limit':
      'float h(float x) { for (int i = 0; i < 16; i++) { x *= 0.9; } return x; }\nfloat f() { float s = 0.0; for (int i = 0; i < 64; i++) { s += h(1.0); } return s; }',
    'an earlier overload of the same name': 'float f(vec2 v) { return v.x; }\nfloat f(float x) { return f(vec2(x)); }',
  };
  for (const [what, code] of Object.entries(accepted)) {
    it(`accepts ${what}`, () => {
      const r = compileCode(code);
      expect(r.diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
      expect(validateGlsl(r.source).ok).toBe(true);
    });
  }

  const refused: Record<string, [code: string, line: number, message: RegExp]> = {
    while: [
      'float f() {\n  float x = 0.0;\n  while (x < 1.0) { x += 0.1; }\n  return x; }',
      3,
      /a while loop is not allowed/,
    ],
    'do-while': [
      'float f() {\n  float x = 0.0;\n  do { x += 0.1; } while (x < 1.0);\n  return x; }',
      3,
      /a do-while loop is not allowed/,
    ],
    'for (;;)': ['float f() { for (;;) { } return 1.0; }', 1, /does not declare its counter/],
    'a bound from a parameter': [
      'float f(int n) { float s = 0.0; for (int i = 0; i < n; i++) { s += 1.0; } return s; }',
      1,
      /bound is not a constant/,
    ],
    'a float counter': [
      'float f() { float s = 0.0; for (float x = 0.0; x < 1.0; x += 0.1) { s += x; } return s; }',
      1,
      /not an int/,
    ],
    'a != condition': [
      'float f() { float s = 0.0; for (int i = 0; i != 7; i += 2) { s += 1.0; } return s; }',
      1,
      /condition is not/,
    ],
    'a counter moving away from the bound': [
      'float f() { float s = 0.0; for (int i = 0; i < 8; i--) { s += 1.0; } return s; }',
      1,
      /moves away/,
    ],
    'a zero step': [
      'float f() { float s = 0.0; for (int i = 0; i < 8; i += 0) { s += 1.0; } return s; }',
      1,
      /step is not/,
    ],
    'the counter assigned in the body': [
      'float f() {\n  float s = 0.0;\n  for (int i = 0; i < 8; i++) {\n    i = 0; s += 1.0; }\n  return s; }',
      3,
      /the body changes i \(line 4\)/,
    ],
    'the counter passed to an out parameter': [
      'void reset(out int k) { k = 0; }\nfloat f() { float s = 0.0; for (int i = 0; i < 8; i++) { reset(i); s += 1.0; } return s; }',
      2,
      /the body changes i/,
    ],
    'a const shadowed by a variable': [
      'float f(int n) { const int N = 8; float s = 0.0; { int N = n; for (int i = 0; i < N; i++) { s += 1.0; } } return s; }',
      1,
      /bound is not a constant/,
    ],
    [`more than ${MAX_LOOP_ITERATIONS} iterations nested`]: [
      'float f() { float s = 0.0; for (int i = 0; i < 33; i++) { for (int j = 0; j < 32; j++) { s += 0.001; } } return s; }',
      1,
      new RegExp(`up to 1056 loop iterations per call, more than the ${MAX_LOOP_ITERATIONS}`),
    ],
    [`more than ${MAX_LOOP_ITERATIONS} iterations through a call`]: [
      'float h(float x) { for (int i = 0; i < 64; i++) { x *= 0.9; } return x; }\nfloat f() { float s = 0.0;\n for (int i = 0; i < 32; i++) { s += h(1.0); } return s; }',
      3,
      /up to 2048 loop iterations/,
    ],
    'a billion iterations': [
      'float f() { float s = 0.0; for (int i = 0; i < 1000000000; i++) { s += 1.0; } return s; }',
      1,
      /up to 1000000000 loop iterations/,
    ],
    recursion: ['float f(float x) {\n  return x > 0.0 ? f(x - 1.0) : 0.0; }', 2, /f\(\) calls itself/],
  };
  for (const [what, [code, line, message]] of Object.entries(refused)) {
    it(`refuses ${what}, at line ${line}`, () => {
      const found = errors(code);
      expect(found.length, JSON.stringify(found)).toBeGreaterThan(0);
      expect(found[0]).toMatchObject({ code: 'code-forbidden', node: 'c', line });
      expect(found[0].message).toMatch(message);
    });
  }

  it('keeps the ports of a node with a bad loop, so its wires stay while the code is fixed', () => {
    const r = compile(
      doc(
        [codeNode('c', 'float f(float x) { while (true) { } return x; }'), node('o', 'output/surface')],
        [edge('c.out', 'o.color')],
      ),
    );
    expect(r.diagnostics.map((d) => d.code)).toEqual(['code-forbidden']);
  });
});
