// The mistakes shader programmers make most in a code node, each reported on the node at
// the line to fix, in words (not a parser's list of expected tokens): a missing ";", brace
// or parenthesis, an unknown identifier, a misspelt type or function, a wrong number of
// arguments, a stray character, an unclosed comment.
import { describe, expect, it } from 'vitest';
import { compile } from '../../src/compiler/compile';
import { mapGlslLog } from '../../src/compiler/mapGlslLog';
import { validateGlsl } from '../../src/node/glslang';
import { codeNode, doc, edge, node } from './docs';

const VEIN = [
  'float vein(vec3 position, float distortion, float frequency, float sharpness) {',
  '    float s = sin(frequency * position.x + distortion);',
  '    s = s * 0.5;',
  '    return pow(1.0 - abs(s), sharpness);',
  '}',
].join('\n');

function errorsFor(code: string) {
  const r = compile(
    doc(
      [node('pos', 'input/position'), codeNode('vein', code), node('o', 'output/surface')],
      [edge('pos.out', 'vein.position'), edge('vein.out', 'o.color')],
    ),
  );
  expect(r.source).toBe('');
  return r.diagnostics.filter((d) => d.severity === 'error');
}

describe('mistakes in a code node', () => {
  const cases: [what: string, code: string, diagnostic: string, line: number, message: RegExp][] = [
    [
      'a ";" deleted at the end of a statement',
      VEIN.replace('s = s * 0.5;', 's = s * 0.5'),
      'code-syntax',
      3,
      /^missing ";" at the end of line 3\b/,
    ],
    [
      'a ";" deleted after a declaration',
      VEIN.replace('distortion);', 'distortion)'),
      'code-syntax',
      2,
      /^missing ";" at the end of line 2\b/,
    ],
    [
      'the closing brace of the function deleted',
      VEIN.replace(/\}$/, ''),
      'code-syntax',
      4,
      /^missing "}" at the end of line 4: the "\{" at line 1 is never closed/,
    ],
    [
      'a closing brace missing before the next function',
      `${VEIN.replace(/\}$/, '')}\nfloat twice(float x) { return x * 2.0; }`,
      'code-syntax',
      4,
      /^missing "}" at the end of line 4/,
    ],
    ['one closing brace too many', `${VEIN}\n}`, 'code-syntax', 6, /unexpected "}": there is no "\{" for it to close/],
    ['a ")" missing', VEIN.replace('abs(s)', 'abs(s'), 'code-syntax', 4, /missing "\)" to close the "\(" at line 4/],
    ['an operand missing', VEIN.replace('s * 0.5', 's *'), 'code-syntax', 3, /missing a value after "\*"/],
    ['a stray character', VEIN.replace('0.5', '0.5 @'), 'code-syntax', 3, /unexpected character "@"/],
    ['an unclosed comment', `${VEIN}\n\n/* notes`, 'code-syntax', 7, /comment is never closed/],
    [
      'an unknown identifier',
      VEIN.replace('s * 0.5', 'sx * 0.5'),
      'code-undeclared',
      3,
      /unknown identifier "sx" \(did you mean s\?\)/,
    ],
    [
      'a misspelt type',
      VEIN.replace('float s =', 'flaot s ='),
      'code-undeclared',
      2,
      /unknown type "flaot" \(did you mean float\?\)/,
    ],
    [
      'a misspelt built-in function',
      VEIN.replace('pow(', 'poww('),
      'code-undeclared',
      4,
      /unknown function "poww" \(did you mean pow\?\)/,
    ],
    [
      'a misspelt library function',
      VEIN.replace('sin(', 'perlin33(vec3(0.0)) + sin('),
      'code-undeclared',
      2,
      /unknown function "perlin33" \(did you mean perlin3\?\)/,
    ],
    [
      'too few arguments to its own function',
      `float twice(float x, float k) { return x * k; }\n${VEIN.replace('s * 0.5', 'twice(s)')}`,
      'code-arguments',
      4,
      /^twice\(\) takes 2 arguments, this call passes 1: twice\(float x, float k\)$/,
    ],
    [
      'too many arguments to a library function',
      VEIN.replace('sin(', 'perlin3(position, 2.0) + sin('),
      'code-arguments',
      2,
      /^perlin3\(\) takes 1 argument, this call passes 2: perlin3\(vec3 p\)$/,
    ],
  ];
  for (const [what, code, diagnostic, line, message] of cases) {
    it(`${what}: ${diagnostic} at line ${line}`, () => {
      const errors = errorsFor(code);
      expect(errors, JSON.stringify(errors)).toHaveLength(1);
      expect(errors[0]).toMatchObject({ code: diagnostic, node: 'vein', line, jsonPath: ['nodes', 1, 'code'] });
      expect(errors[0].message.replace(/^line \d+ of the node's code: /, '')).toMatch(message);
      expect(errors[0].message).not.toMatch(/Expected|but "|found "[a-z]" or/);
    });
  }

  it('a type error the reader does not check is left to the GLSL compiler, which maps it to the node and line (mapGlslLog)', () => {
    const r = compile(doc([codeNode('c', 'float f(float x) {\n    return vec2(x);\n}')]), {
      target: { kind: 'node', node: 'c' },
    });
    expect(r.diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
    const verdict = validateGlsl(r.source);
    expect(verdict.ok).toBe(false);
    expect(mapGlslLog(verdict.log, r)[0]).toMatchObject({ code: 'glsl', node: 'c', line: 2 });
  });
});
