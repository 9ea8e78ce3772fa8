// Code nodes at the size people paste: a long text compiles, validates and keeps its lines;
// each distinct text is read once however many targets compile it; a text over the limit
// is refused naming the node, its size and the limit; nesting too deep is refused in words
// (never a stack overflow), and an operator chain as long as the text is fine.
import { describe, expect, it } from 'vitest';
import { analyseCode, codeReadCount, MAX_CODE_LENGTH } from '../../src/compiler/codeNode';
import { compile } from '../../src/compiler/compile';
import { MAX_NESTING } from '../../src/compiler/readCode';
import { validateGlsl } from '../../src/node/glslang';
import { codeNode, doc, edge, node } from './docs';

/** A vein function with `lines` lines: its body grown by repeating one statement. */
function longCode(lines: number, salt = ''): string {
  const body = Array.from({ length: lines - 4 }, (_, i) =>
    i % 50 === 0 ? `    // step ${i} ${salt}` : '    s = s * 0.999 + 0.0005;',
  );
  return [
    'float vein(vec3 position, float sharpness) {',
    '    float s = sin(position.x);',
    ...body,
    '    return pow(1.0 - abs(s), sharpness);',
    '}',
  ].join('\n');
}

const graph = (code: string) =>
  doc(
    [node('pos', 'input/position'), codeNode('big', code), node('m', 'math/multiply'), node('o', 'output/surface')],
    [edge('pos.out', 'big.position'), edge('big.out', 'm.a'), edge('m.out', 'o.color')],
  );

describe('a 3,000-line code node', () => {
  it('compiles for the output and validates, its lines kept in order', () => {
    const code = longCode(3000, 'validates');
    const r = compile(graph(code));
    expect(r.diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
    const range = r.nodeLines.find((l) => l.kind === 'code' && l.node === 'big');
    expect(range && range.end - range.start + 1).toBe(3000);
    const lines = r.source.split('\n');
    expect(lines[range!.start - 1 + 1]).toBe('    float s = sin(position.x);');
    expect(lines[range!.start - 1 + 2950]).toBe(code.split('\n')[2950]);
    expect(validateGlsl(r.source).ok).toBe(true);
  });

  it('is read once for every target, preview and recompile of the same text (and again only when the text changes)', () => {
    const code = longCode(3000, 'read once');
    const before = codeReadCount();
    const d = graph(code);
    for (const options of [
      {},
      { stage: 'vertex' as const },
      { target: { kind: 'node' as const, node: 'big' } },
      { target: { kind: 'node' as const, node: 'm' } },
    ]) {
      expect(compile(structuredClone(d), options).source).not.toBe('');
    }
    expect(codeReadCount() - before).toBe(1);
    compile(graph(`${code}\n// edited`));
    expect(codeReadCount() - before).toBe(2);
    // Undo: the first text again, still cached.
    compile(graph(code));
    expect(codeReadCount() - before).toBe(2);
  });
});

describe('limits with words', () => {
  it(`a code node over ${MAX_CODE_LENGTH / 1024 / 1024} MiB is refused naming the node, its size and the limit; the rest of the graph still compiles`, () => {
    const line = '    s = s * 0.999 + 0.0005;\n';
    const code = `float f(float s) {\n${line.repeat(Math.ceil(MAX_CODE_LENGTH / line.length) + 10)}    return s;\n}\n`;
    const d = doc(
      [codeNode('huge', code), node('a', 'math/add'), node('o', 'output/surface')],
      [edge('a.out', 'o.color')],
    );
    const r = compile(d, { target: { kind: 'node', node: 'huge' } });
    expect(r.source).toBe('');
    const errors = r.diagnostics.filter((x) => x.severity === 'error');
    expect(errors).toHaveLength(1);
    expect(errors[0]).toMatchObject({ code: 'code-too-large', node: 'huge', line: 1, jsonPath: ['nodes', 0, 'code'] });
    expect(errors[0].message).toMatch(
      /this code is 2\.0 MiB \(\d+ lines\), more than the 2\.0 MiB a code node may hold: split it/,
    );
    expect(compile(d).diagnostics.filter((x) => x.severity === 'error')).toEqual([]);
  });

  it(`nesting deeper than ${MAX_NESTING} levels is a located error, not a stack overflow`, () => {
    const cases = [
      `float f(float x) {\n    return ${'('.repeat(100_000)}x${')'.repeat(100_000)};\n}`,
      `float f(float x) {\n    ${'{'.repeat(100_000)}${'}'.repeat(100_000)}\n    return x;\n}`,
      `float f(float x) {\n    ${'if (x > 0.0) '.repeat(50_000)}x = 1.0;\n    return x;\n}`,
      `float f(float x) {\n    return ${'-'.repeat(100_000)}x;\n}`,
      `float f(float x) { float y;\n    ${'y = '.repeat(100_000)}x;\n    return y;\n}`,
    ];
    for (const code of cases) {
      const a = analyseCode(code);
      expect(a.ok).toBe(false);
      expect(!a.ok && a.problems).toEqual([
        expect.objectContaining({
          code: 'code-syntax',
          line: 2,
          message: expect.stringContaining(`nests deeper than ${MAX_NESTING} levels`),
        }),
      ]);
    }
  });

  it(`nesting of ${MAX_NESTING - 6} levels is accepted`, () => {
    const depth = MAX_NESTING - 6;
    const a = analyseCode(`float f(float x) {\n    return ${'('.repeat(depth)}x${')'.repeat(depth)};\n}`);
    expect(a.ok && a.nameProblems).toEqual([]);
  });

  it('an expression of 20,000 terms (as deep as it is long) is checked without overflowing and validates', () => {
    const code = `float f(float x) {\n    return ${Array.from({ length: 20_000 }, () => 'x').join(' + ')};\n}`;
    const r = compile(doc([codeNode('c', code)]), { target: { kind: 'node', node: 'c' } });
    expect(r.diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
    expect(r.source).toContain('x + x + x');
  });
});
