// No user string can change the generated program outside its code node: the same graph
// built with plain strings and with hostile ones (GLSL fragments, newlines, line
// continuations, directives, control and unicode characters in labels, ids, group and
// interface port names, parameter names, the document name) compiles to byte-identical
// sources, uniforms and line maps; hostile comments in code nodes change only the code
// node's own lines. Code nodes cannot reach outside themselves (directives, globals,
// main) nor hang the GPU (unbounded loops, recursion).
import fc from 'fast-check';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { compile } from '../../src/compiler/compile';
import { parseGraph } from '../../src/compiler/parseGraph';
import type { CompileOptions, CompileResult } from '../../src/compiler/types';
import type { GraphDocument } from '../../src/graph/types';
import { validateGlsl, validateGlslBatch } from '../../src/node/glslang';
import { commentedCode, hostileStrings, hostileText } from './arbitraries/hostileStrings';
import { buildGraph, graphPlanArb, PLAIN_STRINGS } from './arbitraries/wellFormedGraph';
import { fuzzRuns, fuzzTimeout } from './fuzzConfig';
import { runCli } from '../cli/runCli';

/** The same targets in both documents: nodes by their place in the root graph. */
function targets(doc: GraphDocument): CompileOptions[] {
  const consumed = new Set(doc.edges.map((e) => e.from.node));
  return [
    {},
    { stage: 'vertex' },
    ...doc.nodes
      .filter((n) => !consumed.has(n.id) && n.type !== 'output/surface')
      .map((n) => ({ target: { kind: 'node' as const, node: n.id } })),
  ];
}

/** A compile result with node ids replaced by their index, so two documents with different ids compare. */
function comparable(r: CompileResult, ids: ReadonlyMap<string, number>, dropCode: boolean) {
  const lines = r.source.split('\n');
  const code = r.nodeLines.filter((l) => l.kind === 'code');
  // Code-node lines are the user's code; everything else must match exactly.
  const outside = dropCode ? lines.filter((_, i) => !code.some((l) => i + 1 >= l.start && i + 1 <= l.end)) : lines;
  const id = (n: string) => ids.get(n) ?? n;
  return {
    source: outside.join('\n'),
    // `param` names the parameter for the editor (an interface port name, say): data, not source.
    uniforms: r.uniforms.map((u) => ({
      ...u,
      param: undefined,
      node: id(u.node),
      path: u.path.map(id),
      group: u.group === undefined ? undefined : 'g',
    })),
    nodeLines: dropCode
      ? r.nodeLines.filter((l) => l.kind !== 'code').map((l) => ({ kind: l.kind, node: id(l.node) }))
      : r.nodeLines.map((l) => ({ ...l, node: id(l.node), path: l.path.map(id) })),
    errors: r.diagnostics.filter((d) => d.severity === 'error').map((d) => d.code),
  };
}

/** Every id of a document (root, groups, edges) by its position, to map one document's ids onto the other's. */
function idIndex(doc: GraphDocument): Map<string, number> {
  const ids = [
    ...doc.nodes.map((n) => n.id),
    ...Object.values(doc.groups).flatMap((g) => [g.id, ...g.nodes.map((n) => n.id)]),
  ];
  return new Map(ids.map((id, i) => [id, i]));
}

/** Sources of the hostile documents, validated in one batch after a property's run. */
type Collected = { source: string; stage: 'frag' | 'vert'; doc: GraphDocument }[];

function checkSame(plain: GraphDocument, hostile: GraphDocument, dropCode: boolean, collect?: Collected): void {
  const plainIds = idIndex(plain);
  const hostileIds = idIndex(hostile);
  const plainTargets = targets(plain);
  const hostileTargets = targets(hostile);
  expect(hostileTargets).toHaveLength(plainTargets.length);
  plainTargets.forEach((options, k) => {
    const a = compile(plain, options);
    const b = compile(hostile, hostileTargets[k]);
    expect(comparable(b, hostileIds, dropCode)).toEqual(comparable(a, plainIds, dropCode));
    if (b.source && !dropCode) expect(b.source).toBe(a.source);
    if (b.source && collect)
      collect.push({ source: b.source, stage: options.stage === 'vertex' ? 'vert' : 'frag', doc: hostile });
  });
}

describe('hostile user strings', () => {
  it(
    'in labels, ids, group and interface port names, parameter names and the document name leave the program byte-identical',
    () => {
      fc.assert(
        fc.property(graphPlanArb(6), fc.array(hostileText, { minLength: 1, maxLength: 12 }), (plan, pool) => {
          const plain = buildGraph(plan, PLAIN_STRINGS).doc;
          const hostile = buildGraph(plan, hostileStrings(pool)).doc;
          checkSame(plain, hostile, false);
        }),
        { numRuns: fuzzRuns(150) },
      );
    },
    fuzzTimeout(30_000),
  );

  it(
    'in code-node comments change nothing outside the code node, and the program stays valid',
    async () => {
      const collected: Collected = [];
      fc.assert(
        fc.property(graphPlanArb(6), fc.array(hostileText, { minLength: 1, maxLength: 12 }), (plan, pool) => {
          const plain = buildGraph(plan, PLAIN_STRINGS).doc;
          const hostile = buildGraph(plan, { ...hostileStrings(pool), code: commentedCode(pool) }).doc;
          checkSame(plain, hostile, true, collected);
        }),
        { numRuns: fuzzRuns(150) },
      );
      const verdicts = await validateGlslBatch(collected);
      const bad = verdicts.findIndex((v) => !v.ok);
      if (bad >= 0) expect.fail(`glslangValidator: ${verdicts[bad].log}\n${JSON.stringify(collected[bad].doc)}`);
      expect(collected.length).toBeGreaterThan(0);
    },
    fuzzTimeout(30_000),
  );
});

/** A graph whose output is one code node's `out` (its inputs left unconnected). */
function codeGraph(code: string): GraphDocument {
  return {
    format: 'texgraph/1',
    nodes: [
      { id: 'c', type: 'code', position: [0, 0], params: {}, code },
      { id: 'out', type: 'output/surface', position: [200, 0], params: {} },
    ],
    edges: [{ id: 'e', from: { node: 'c', port: 'out' }, to: { node: 'out', port: 'color' } }],
    groups: {},
  };
}

const errorsOf = (code: string) => compile(codeGraph(code)).diagnostics.filter((d) => d.severity === 'error');

/**
 * A code node that hides code from the checks: the parser reads line 2's `/*` as the start
 * of a block comment that line 4 closes, but GLSL compilers join line 1's `//` comment with
 * line 2 (the trailing backslash), so for them line 3 is code: an overload of a library
 * function with an endless loop, which the visible function calls.
 */
export const HIDDEN_LOOP =
  '// \\\n/*\nfloat perlin3(vec2 q) { float s = 0.0; while (true) { s += 1.0; } return s; }\n// */\nfloat f(vec3 p) { return perlin3(p.xy); }\n';
/** The same with a lone carriage return: GLSL compilers end the comment there, the parser does not. */
export const HIDDEN_AFTER_CR =
  'float g(float q) { return q; } // \r float perlin3(vec2 q) { float s = 0.0; while (true) { s += 1.0; } return s; }\nfloat f(vec3 p) { return perlin3(p.xy); }\n';

const UNBOUNDED = {
  while: 'float f() { float x = 0.0; while (x < 1.0) { x += 0.0; } return x; }',
  'do-while': 'float f() { float s = 0.0; do { s += 1.0; } while (s > 0.0); return s; }',
  'for (;;)': 'float f() { float s = 0.0; for (;;) { s += 1.0; } return s; }',
  'bound from a parameter': 'float f(int n) { float s = 0.0; for (int i = 0; i < n; i++) { s += 1.0; } return s; }',
  'condition that never fails': 'float f() { float s = 0.0; for (int i = 0; i >= 0; i++) { s += 1.0; } return s; }',
  'counter reset in the body':
    'float f() { float s = 0.0; for (int i = 0; i < 4; i++) { i = 0; s += 1.0; } return s; }',
  'bound of 100,000,000': 'float f() { float s = 0.0; for (int i = 0; i < 100000000; i++) { s += 1.0; } return s; }',
};

describe('file names', () => {
  it('do not reach the program: texgraph compile prints the same source whatever the graph file is called', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'texgraph-names-'));
    try {
      const doc = buildGraph(fc.sample(graphPlanArb(4), { numRuns: 1, seed: 7 })[0]).doc;
      // A file name cannot hold "/", so no "*/"; the rest of a comment-closing attack can be there.
      const names = [
        'plain.json',
        '* uniform float x; void main(){} *.json',
        'line\nbreak #define main x.json',
        'back\\slash.json',
        '\u00e9 \u{1f3a8} \u202e.json',
        '--target=x.json',
      ];
      const outputs: string[] = [];
      for (const name of names) {
        const path = join(dir, name);
        writeFileSync(path, JSON.stringify(doc));
        const r = await runCli(['compile', path]);
        expect(r.code, r.stderr).toBe(0);
        outputs.push(r.stdout);
      }
      expect(new Set(outputs).size).toBe(1);
      expect(outputs[0]).toBe(compile(doc).source);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });
});

describe('code nodes stay inside themselves', () => {
  it('preprocessor directives, uniforms, shader inputs and outputs, globals, precision, prototypes and main are refused at their line', () => {
    const cases: [string, number][] = [
      ['#define X 1\nfloat f() { return 1.0; }', 1],
      ['float f() { return 1.0; }\n  #version 100', 2],
      ['float f() { return 1.0; }\n#extension GL_OES_standard_derivatives : enable', 2],
      ['uniform float u;\nfloat f() { return u; }', 1],
      ['float f() { return 1.0; }\nin vec3 p;', 2],
      ['out vec4 color;\nfloat f() { return 1.0; }', 1],
      ['float g = 1.0;\nfloat f() { return g; }', 1],
      ['const float K = 2.0;\nfloat f() { return K; }', 1],
      ['precision mediump float;\nfloat f() { return 1.0; }', 1],
      ['float h(float x);\nfloat f() { return 1.0; }', 1],
      ['struct S { float a; };\nfloat f() { return 1.0; }', 1],
      ['float f() { return 1.0; }\nvoid main() { }', 2],
      ['float f() { return tg_position.x; }', 1],
      ['float f() { tg_fragColor = vec4(1.0); return 1.0; }', 1],
    ];
    for (const [code, line] of cases) {
      const errors = errorsOf(code);
      expect(errors.length, code).toBeGreaterThan(0);
      expect(errors[0].line, code).toBe(line);
      expect(errors[0].node).toBe('c');
    }
  });

  it('bounded loops compile and validate', () => {
    for (const code of [
      'float f() { float s = 0.0; for (int i = 0; i < 8; i++) { s += float(i); } return s; }',
      'float f() { float s = 0.0; for (int i = 16; i > 0; i--) { if (s > 3.0) break; s += 0.5; } return s; }',
      'float f() { float s = 0.0; for (int i = 0; i < 16; i++) { for (int j = 0; j <= 16; j += 2) { s += 0.01; } } return s; }',
    ]) {
      const r = compile(codeGraph(code));
      expect(
        r.diagnostics.filter((d) => d.severity === 'error'),
        code,
      ).toEqual([]);
      expect(validateGlsl(r.source).ok).toBe(true);
    }
  });

  it('a shared graph whose code would read differently to a GLSL compiler is refused when it is opened', () => {
    for (const code of [
      HIDDEN_LOOP,
      HIDDEN_AFTER_CR,
      'float f() { return 1.0; } /* \u0000 */',
      'float f() { return 1.0; }\n// \\',
    ]) {
      const r = parseGraph(JSON.stringify(codeGraph(code)));
      expect(r.ok).toBe(false);
      const errors = r.diagnostics.filter((d) => d.severity === 'error');
      expect(errors.map((d) => [d.code, d.jsonPath])).toContainEqual(['code-characters', ['nodes', 0, 'code']]);
      // The compiler's port resolver refuses the same text (node-ports): nothing else is wrong.
      expect(errors.every((d) => d.node === 'c' && ['code-characters', 'node-ports'].includes(d.code))).toBe(true);
    }
  });
});

// Code-node text a GLSL compiler reads differently, loops that may not end, recursion,
// and documents that skipped parseDocument (compile() is also called on text typed in the
// editor): compile() refuses them with located errors and never throws.
describe('compile() and untrusted code and documents', () => {
  it('refuses a line continuation in a code node (HIDDEN_LOOP: an endless loop the checks would not see; glslang only warns)', () => {
    expect(errorsOf(HIDDEN_LOOP).map((d) => [d.code, d.line])).toEqual([['code-forbidden', 1]]);
  });

  it('refuses a lone carriage return in a code node (HIDDEN_AFTER_CR)', () => {
    expect(errorsOf(HIDDEN_AFTER_CR).map((d) => [d.code, d.line])).toEqual([['code-forbidden', 1]]);
  });

  it('refuses NUL in a code node (glslang and drivers stop reading there: the rest of the program would vanish)', () => {
    expect(errorsOf('float f() { return 1.0; } /* \u0000 */').map((d) => d.message)).toEqual([
      expect.stringContaining('U+0000'),
    ]);
  });

  for (const [what, code] of Object.entries(UNBOUNDED)) {
    it(`refuses a loop that may not end, at its line: ${what}`, () => {
      const errors = errorsOf(code);
      expect(errors.map((d) => [d.code, d.line, d.node])).toEqual([['code-forbidden', 1, 'c']]);
      expect(errors[0].message).toMatch(/loop/);
    });
  }

  it('refuses recursion in a code node (GLSL ES 3.00 forbids it; glslang without linking does not notice)', () => {
    expect(errorsOf('float f(float x) { return x > 0.0 ? f(x - 1.0) : 0.0; }').map((d) => d.message)).toEqual([
      expect.stringContaining('calls itself'),
    ]);
    // Calling an earlier overload of the same name is not recursion.
    expect(errorsOf('float f(vec2 v) { return v.x; }\nfloat f(float x) { return f(vec2(x)); }')).toEqual([]);
  });

  it('returns diagnostics instead of throwing for a group reference named like an Object.prototype member', () => {
    const doc: GraphDocument = {
      format: 'texgraph/1',
      nodes: [
        { id: 'g', type: 'group', group: 'constructor', position: [0, 0], params: {} },
        { id: 'out', type: 'output/surface', position: [0, 0], params: {} },
      ],
      edges: [{ id: 'e', from: { node: 'g', port: 'y' }, to: { node: 'out', port: 'color' } }],
      groups: {},
    };
    expect(
      compile(doc)
        .diagnostics.filter((d) => d.severity === 'error')
        .map((d) => d.code),
    ).toContain('missing-group');
  });

  it('returns a diagnostic instead of overflowing the stack for groups nested 10,000 deep (documents that skipped parseDocument)', () => {
    const groups: Record<string, GraphDocument['groups'][string]> = {};
    const D = 10_000;
    for (let i = 0; i < D; i++) {
      const inner =
        i + 1 < D
          ? { id: 'inner', type: 'group', group: `g${i + 1}`, position: [0, 0] as const, params: {} }
          : { id: 'inner', type: 'input/time', position: [0, 0] as const, params: {} };
      groups[`g${i}`] = {
        id: `g${i}`,
        name: 'g',
        inputs: [],
        outputs: [{ name: 'y', type: 'float' }],
        nodes: [inner, { id: 'o', type: 'group/output', position: [0, 0], params: {} }],
        edges: [{ id: 'e', from: { node: 'inner', port: i + 1 < D ? 'y' : 'out' }, to: { node: 'o', port: 'y' } }],
      };
    }
    const doc: GraphDocument = {
      format: 'texgraph/1',
      nodes: [
        { id: 'g', type: 'group', group: 'g0', position: [0, 0], params: {} },
        { id: 'out', type: 'output/surface', position: [0, 0], params: {} },
      ],
      edges: [{ id: 'e', from: { node: 'g', port: 'y' }, to: { node: 'out', port: 'color' } }],
      groups,
    };
    expect(compile(doc).diagnostics).toEqual([
      expect.objectContaining({ severity: 'error', code: 'group-too-deep', jsonPath: ['groups', 'g0'] }),
    ]);
  });
});
