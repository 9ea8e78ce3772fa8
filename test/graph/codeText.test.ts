// Characters that would make a GLSL compiler read a code node differently from the
// compiler's checks are refused when a document is read, at their line.
import { describe, expect, it } from 'vitest';
import { codeTextProblem } from '../../src/graph/codeText';
import { parseDocument } from '../../src/graph/parseDocument';
import { fakeResolver } from './fakeResolver';
import { doc, node } from './builders';

describe('codeTextProblem', () => {
  it('accepts ordinary GLSL with LF or CR LF line breaks, tabs, unicode comments and backslashes inside a line', () => {
    for (const code of [
      'float f(float x) {\n\treturn x;\n}\n',
      'float f(float x) {\r\n  return x; // é ✓ \\ not at the end\r\n}',
      '\v\ffloat f() { return 1.0; }',
    ])
      expect(codeTextProblem(code)).toBeNull();
  });

  it('refuses line continuations, lone carriage returns and control characters, at their line', () => {
    expect(codeTextProblem('float f() { return 1.0; }\n// trailing \\')).toMatchObject({
      line: 2,
      message: expect.stringContaining('line continuation'),
    });
    expect(codeTextProblem('// \\\n/*\nfloat g() { return 0.0; }\n// */\nfloat f() { return 1.0; }')).toMatchObject({
      line: 1,
    });
    expect(codeTextProblem('float f() { return 1.0; } // x \\\r\nuniform float u;')).toMatchObject({ line: 1 });
    expect(codeTextProblem('float f() {\n return 1.0; } // \r uniform float evil;')).toMatchObject({
      line: 2,
      message: expect.stringContaining('carriage return'),
    });
    expect(codeTextProblem('float f() {\n\n return 1.0; } /* \u0000 */')).toMatchObject({
      line: 3,
      message: expect.stringContaining('U+0000'),
    });
    expect(codeTextProblem('float f() { return 1.0; } \u001b[2J')).toMatchObject({
      line: 1,
      message: expect.stringContaining('U+001B'),
    });
    expect(codeTextProblem('float f() { return 1.0; }\u007f')).toMatchObject({
      message: expect.stringContaining('U+007F'),
    });
  });
});

describe('parseDocument and code text', () => {
  it('refuses a document whose code node holds a line continuation, naming the node, the line and the JSON path', () => {
    const d = doc([
      node('pos', 'input/position'),
      node('c', 'code', { code: 'float f(float x) { return x; } // \\\nfloat g() { return 1.0; }' }),
    ]);
    const r = parseDocument(JSON.stringify(d), { resolvePorts: fakeResolver });
    expect(r.ok).toBe(false);
    expect(r.diagnostics.filter((x) => x.severity === 'error')).toEqual([
      expect.objectContaining({
        code: 'code-characters',
        node: 'c',
        line: 1,
        jsonPath: ['nodes', 1, 'code'],
        message: expect.stringMatching(
          /^nodes\[1\]\.code: code node "c", line 1 of its code: a backslash at the end of a line/,
        ),
      }),
    ]);
  });

  it('checks code nodes inside groups too', () => {
    const d = doc([node('out', 'output/surface')], [], {
      G: {
        id: 'G',
        name: 'g',
        inputs: [],
        outputs: [],
        nodes: [node('c', 'code', { code: 'float f() { return 1.0; }\r' })],
        edges: [],
      },
    });
    const r = parseDocument(d, { resolvePorts: fakeResolver });
    expect(r.diagnostics.filter((x) => x.severity === 'error').map((x) => x.jsonPath)).toEqual([
      ['groups', 'G', 'nodes', 0, 'code'],
    ]);
  });
});
