// Hostile and broken documents: whatever the input, parseGraph returns (never throws)
// within a time bound, rejects what is wrong with messages that carry JSON paths into
// the input, accepts what is still valid (and then it compiles and saves back
// unchanged), and changes nothing global (prototypes, built-ins, globalThis).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { compile } from '../../src/compiler/compile';
import { parseGraph } from '../../src/compiler/parseGraph';
import { formatJsonPath } from '../../src/graph/jsonPath';
import { MAX_DIAGNOSTICS, type ParseResult } from '../../src/graph/parseDocument';
import type { GraphDocument } from '../../src/graph/types';
import { buildGraph, graphPlanArb } from './arbitraries/wellFormedGraph';
import {
  at,
  clone,
  deepText,
  deepValue,
  hostileString,
  locations,
  mutate,
  mutationArb,
  RESERVED,
  setAt,
  type Path,
} from './arbitraries/mutations';
import { fuzzRuns, fuzzTimeout } from './fuzzConfig';
import { globalChanges, snapshotGlobals } from './globalState';

const baseline = snapshotGlobals();
const docArb = graphPlanArb(4).map((p) => buildGraph(p).doc);

/** A small document with every kind of object: groups with interface ports and defaults, ramps, settings, code, a view. */
const RICH: GraphDocument = {
  format: 'texgraph/1',
  name: 'rich',
  nodes: [
    { id: 'pos', type: 'input/position', position: [0, 0], params: {} },
    {
      id: 'fbm',
      type: 'fractal/fbm',
      position: [200, 0],
      params: { octaves: 4, period: [4, 4, 4], filtered: true },
      settings: { basis: 'simplex3' },
      label: 'Noise',
      color: '#336699',
    },
    {
      id: 'ramp',
      type: 'color/ramp',
      position: [400, 0],
      params: {
        ramp: {
          interpolation: 'smooth',
          stops: [
            { pos: 0, color: [0, 0, 0, 1] },
            { pos: 1, color: [1, 0.5, 0, 1] },
          ],
        },
      },
      preview: 'sphere',
    },
    { id: 'g', type: 'group', group: 'G', position: [400, 200], params: { k: 2 } },
    {
      id: 'code',
      type: 'code',
      position: [600, 200],
      params: { s: 0.5 },
      code: 'float f(float x, float s) { return x * s; }',
    },
    { id: 'out', type: 'output/surface', position: [800, 0], params: {} },
  ],
  edges: [
    { id: 'e1', from: { node: 'pos', port: 'out' }, to: { node: 'fbm', port: 'p' } },
    { id: 'e2', from: { node: 'fbm', port: 'out' }, to: { node: 'ramp', port: 't' } },
    { id: 'e3', from: { node: 'ramp', port: 'out' }, to: { node: 'out', port: 'color' } },
    { id: 'e4', from: { node: 'fbm', port: 'out' }, to: { node: 'g', port: 'x' } },
    { id: 'e5', from: { node: 'g', port: 'y' }, to: { node: 'code', port: 'x' } },
    { id: 'e6', from: { node: 'code', port: 'out' }, to: { node: 'out', port: 'displacement' } },
  ],
  groups: {
    G: {
      id: 'G',
      name: 'Scale',
      inputs: [
        { name: 'x', type: 'float', default: 0.5 },
        { name: 'k', type: 'float' },
      ],
      outputs: [{ name: 'y', type: 'float' }],
      nodes: [
        { id: 'i', type: 'group/input', position: [0, 0], params: {} },
        { id: 'm', type: 'math/multiply', position: [200, 0], params: {} },
        { id: 'o', type: 'group/output', position: [400, 0], params: {} },
      ],
      edges: [
        { id: 'a', from: { node: 'i', port: 'x' }, to: { node: 'm', port: 'a' } },
        { id: 'b', from: { node: 'i', port: 'k' }, to: { node: 'm', port: 'b' } },
        { id: 'c', from: { node: 'm', port: 'out' }, to: { node: 'o', port: 'y' } },
      ],
    },
  },
  view: { x: 10, y: -20, zoom: 1.5 },
};

/** Runs parseGraph and times it: wall-clock ms, and the CPU ms of this process (its threads: GC included). */
function timedParse(input: unknown): { result: ParseResult; ms: number; cpuMs: number } {
  const cpu = process.cpuUsage();
  const t0 = performance.now();
  const result = parseGraph(input);
  const ms = performance.now() - t0;
  const used = process.cpuUsage(cpu);
  return { result, ms, cpuMs: (used.user + used.system) / 1000 };
}

/**
 * timedParse for the big cases, whose bound is on CPU time: each test file runs in its own
 * process (vitest's forks pool), so other work on a shared machine does not count, while
 * wall-clock time there can be several times longer. The wall-clock time is bounded too,
 * loosely, against hangs.
 */
/**
 * The bound of the 100,000-item cases: a few seconds of CPU on a quiet machine, 5.4 to 6.3 on
 * a loaded one (the process's CPU time counts its GC threads, which contention slows too);
 * work that grew with the square of the count would take hours.
 */
const CPU_LIMIT_MS = 15_000;

function parseWithin(input: unknown, cpuLimitMs: number): { result: ParseResult; ms: number } {
  const timed = timedParse(input);
  expect(timed.cpuMs, `CPU time of parseGraph (wall ${timed.ms.toFixed(0)} ms)`).toBeLessThan(cpuLimitMs);
  expect(timed.ms).toBeLessThan(cpuLimitMs * 8);
  return { result: timed.result, ms: timed.cpuMs };
}

/** The shape every result must have: located, well-formed diagnostics; an error whenever it is refused. */
function checkWellFormed(result: ParseResult, input: unknown): void {
  expect(result.diagnostics.length).toBeLessThanOrEqual(MAX_DIAGNOSTICS);
  if (!result.ok) expect(result.diagnostics.some((d) => d.severity === 'error')).toBe(true);
  const migrated =
    typeof input === 'object' && input !== null && (input as { format?: unknown }).format === 'texgraph/0';
  for (const d of result.diagnostics) {
    expect(['error', 'warning']).toContain(d.severity);
    expect(d.code).toMatch(/^[a-z-]+$/);
    expect(d.message.length).toBeGreaterThan(10);
    expect(Array.isArray(d.jsonPath)).toBe(true);
    const path = d.jsonPath ?? [];
    for (const key of path) expect(typeof key === 'string' || typeof key === 'number').toBe(true);
    if (d.code === 'json-syntax' || d.code === 'unreadable') continue;
    expect(d.message.startsWith(`${formatJsonPath(path) || 'document'}: `), d.message).toBe(true);
    // The path leads into the input: all of it, or all but a missing last key.
    if (!migrated && typeof input === 'object' && path.length > 0)
      expect(at(input, path.slice(0, -1)), `${d.message} (path ${JSON.stringify(path)})`).toBeDefined();
  }
}

/** An accepted document is usable: it compiles without throwing and saves back unchanged (as JSON: -0 is saved as 0). */
function checkAccepted(result: ParseResult): void {
  if (!result.ok) return;
  expect(() => compile(result.doc)).not.toThrow();
  const saved = JSON.stringify(result.doc);
  const again = parseGraph(saved);
  expect(again.ok).toBe(true);
  expect(again.ok && JSON.stringify(again.doc)).toBe(saved);
}

function kindOf(v: unknown): string {
  return v === null ? 'null' : Array.isArray(v) ? 'array' : typeof v;
}

/** Whether one path is a prefix of the other. */
function related(a: Path, b: readonly (string | number)[]): boolean {
  const n = Math.min(a.length, b.length);
  for (let i = 0; i < n; i++) if (a[i] !== b[i]) return false;
  return true;
}

describe('the rich document', () => {
  it("is valid, so every refusal below is the mutation's doing", () => {
    const r = parseGraph(RICH);
    expect(r.diagnostics).toEqual([]);
    expect(compile(RICH).diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
  });
});

describe('mutated documents', () => {
  it(
    'are accepted or refused with messages located in the input, in bounded time, changing nothing global',
    () => {
      let refused = 0;
      let slowest = 0;
      fc.assert(
        fc.property(docArb, fc.array(mutationArb, { minLength: 1, maxLength: 3 }), (doc, mutations) => {
          const { value, changed } = mutate(doc, mutations);
          const { result, ms } = timedParse(value);
          slowest = Math.max(slowest, ms);
          expect(ms).toBeLessThan(2000);
          checkWellFormed(result, value);
          checkAccepted(result);
          if (!result.ok) refused++;
          // A value of another JSON kind at a known place is refused at (or around) that place.
          const m = mutations.length === 1 ? mutations[0] : undefined;
          if (m?.kind === 'replace' && !result.ok && kindOf(at(value, changed[0])) !== kindOf(at(doc, changed[0]))) {
            const where = changed[0];
            const located = result.diagnostics.some((d) => d.severity === 'error' && related(where, d.jsonPath ?? []));
            expect(located, `${JSON.stringify(where)}: ${result.diagnostics.map((d) => d.message).join(' | ')}`).toBe(
              true,
            );
          }
          // The same through JSON text, where the value survives serialisation.
          let text: string | undefined;
          try {
            text = JSON.stringify(value);
          } catch {
            text = undefined; // 10,000-level nesting: JSON.stringify itself overflows; the text forms are tested below
          }
          if (text !== undefined) {
            const fromText = timedParse(text);
            expect(fromText.ms).toBeLessThan(2000);
            checkWellFormed(fromText.result, JSON.parse(text));
          }
          expect(globalChanges(baseline)).toEqual([]);
        }),
        { numRuns: fuzzRuns(1000) },
      );
      expect(refused).toBeGreaterThan(0);
      console.log(`mutated documents: slowest parse ${slowest.toFixed(0)} ms`);
    },
    fuzzTimeout(20_000),
  );

  it(
    'truncated anywhere, say where and that the file looks truncated',
    () => {
      fc.assert(
        fc.property(
          docArb,
          fc.double({ min: 0, max: 1, maxExcluded: true, noNaN: true }),
          fc.boolean(),
          (doc, cut, pretty) => {
            const text = JSON.stringify(doc, null, pretty ? 2 : undefined);
            const r = parseGraph(text.slice(0, Math.floor(cut * text.length)));
            expect(r.ok).toBe(false);
            expect(r.diagnostics).toHaveLength(1);
            const d = r.diagnostics[0];
            expect(d.code).toBe('json-syntax');
            expect(d.line).toBeGreaterThanOrEqual(1);
            expect(d.message).toMatch(/looks truncated/);
          },
        ),
        { numRuns: fuzzRuns(300) },
      );
    },
    fuzzTimeout(3_000),
  );
});

describe('unicode and control characters', () => {
  it(
    'in every string of a document give located results; in labels and names they are kept exactly',
    () => {
      fc.assert(
        fc.property(
          docArb,
          fc.array(hostileString, { minLength: 1, maxLength: 8 }),
          fc.nat(),
          (doc, strings, start) => {
            const value = clone(doc) as unknown;
            const all = locations(value).filter((l) => typeof l.value === 'string');
            all.forEach((l, i) => setAt(value, l.path, strings[(start + i) % strings.length]));
            const r = parseGraph(value);
            checkWellFormed(r, value);
            checkAccepted(r);
            // Free-text fields take anything.
            const texts = clone(doc) as unknown as {
              name?: string;
              nodes: { label?: string }[];
              groups: Record<string, { name: string }>;
            };
            texts.name = strings[0];
            texts.nodes.forEach((n, i) => (n.label = strings[i % strings.length]));
            for (const g of Object.values(texts.groups)) g.name = strings[strings.length - 1];
            const kept = parseGraph(JSON.stringify(texts));
            expect(kept.ok, kept.diagnostics.map((d) => d.message).join('\n')).toBe(true);
            expect(kept.ok && kept.doc.name).toBe(strings[0]);
            expect(kept.ok && kept.doc.nodes.map((n) => n.label)).toEqual(texts.nodes.map((n) => n.label));
            checkAccepted(kept);
          },
        ),
        { numRuns: fuzzRuns(300) },
      );
      expect(globalChanges(baseline)).toEqual([]);
    },
    fuzzTimeout(10_000),
  );
});

describe('deep nesting', () => {
  it('10,000 levels at every place of a document are refused (or dropped as unknown) in under 1 s of CPU each, as values and as text', () => {
    const places = locations(RICH);
    let slowest = 0;
    for (const { path } of places) {
      for (const kind of ['array', 'object'] as const) {
        const value = setAt(clone(RICH), path, deepValue(10_000, kind));
        const a = timedParse(value);
        checkWellFormed(a.result, value);
        if (path.length > 0) expect(a.result.ok, `${formatJsonPath(path)} ${kind}`).toBe(false);
        // As text: a marker string swapped for the nested text.
        const marked = JSON.stringify(setAt(clone(RICH), path, '@@DEEP@@')).replace(
          '"@@DEEP@@"',
          deepText(10_000, kind),
        );
        const b = timedParse(marked);
        expect(b.result.ok).toBe(a.result.ok);
        expect(b.result.diagnostics.map((d) => d.message)).toEqual(a.result.diagnostics.map((d) => d.message));
        // CPU time, not wall-clock: a loaded machine stretches wall-clock time several times over
        slowest = Math.max(slowest, a.cpuMs, b.cpuMs);
      }
    }
    expect(slowest).toBeLessThan(1000);
    console.log(`deep nesting: ${places.length} places x 2 kinds, slowest ${slowest.toFixed(0)} ms of CPU`);
  });

  it('whole documents nested 10,000 and 1,000,000 levels deep are refused with a message', () => {
    for (const depth of [10_000, 1_000_000]) {
      for (const kind of ['array', 'object'] as const) {
        const { result } = parseWithin(deepText(depth, kind), CPU_LIMIT_MS);
        expect(result.ok).toBe(false);
        expect(result.diagnostics[0].message).toMatch(
          kind === 'array' ? /expected a texgraph document/ : /has no "format"/,
        );
      }
    }
    // An unknown property may hold anything: it is dropped with a warning.
    const r = parseGraph(JSON.stringify({ ...RICH, extra: '@' }).replace('"@"', deepText(10_000, 'object')));
    expect(r.ok).toBe(true);
    expect(r.diagnostics).toEqual([
      expect.objectContaining({ code: 'unknown-property', jsonPath: ['extra'], severity: 'warning' }),
    ]);
  });
});

describe('large and deeply nested code texts', () => {
  const line = '    s = s * 0.999 + 0.0005;\n';
  const fn = (body: string) => `float f(float s) {\n${body}    return s;\n}\n`;
  const texts: Record<string, string> = {
    '10,000 lines': fn(line.repeat(10_000)),
    'over the size limit': fn(line.repeat(80_000)),
    '100,000 nested parentheses': fn(`    s = ${'('.repeat(100_000)}s${')'.repeat(100_000)};\n`),
    '100,000 nested blocks': fn(`    ${'{'.repeat(100_000)}${'}'.repeat(100_000)}\n`),
    '100,000 opening braces': fn(`    ${'{'.repeat(100_000)}\n`),
    '50,000 nested ifs': fn(`    ${'if (s > 0.0) '.repeat(50_000)}s = 1.0;\n`),
    '20,000 functions': Array.from({ length: 20_000 }, (_, i) => `float f${i}(float x) { return x + ${i}.0; }\n`).join(
      '',
    ),
    'a 100,000-term sum': fn(`    s = ${Array.from({ length: 100_000 }, () => 's').join(' + ')};\n`),
    '10,000 unknown names': fn(Array.from({ length: 10_000 }, (_, i) => `    s += unknown_${i};\n`).join('')),
  };
  for (const [what, code] of Object.entries(texts)) {
    it(`${what} in a code node give located results (never a throw), and an accepted document compiles`, () => {
      const input = JSON.stringify({ ...RICH, nodes: RICH.nodes.map((n) => (n.id === 'code' ? { ...n, code } : n)) });
      const { result } = timedParse(input);
      checkWellFormed(result, JSON.parse(input));
      checkAccepted(result);
      for (const d of result.diagnostics.filter((x) => x.severity === 'error')) {
        expect(d.node, d.message).toBe('code');
        expect(d.message).not.toMatch(/RangeError|Maximum call stack|Invalid array length/);
      }
      const r = compile(JSON.parse(input) as GraphDocument, { target: { kind: 'node', node: 'code' } });
      for (const d of r.diagnostics)
        expect(d.message).not.toMatch(/RangeError|Maximum call stack|Invalid array length/);
    });
  }
});

describe('prototype-pollution keys', () => {
  it('at every level of a document are refused at exactly their place, and pollute nothing', () => {
    const objects = locations(RICH).filter(
      (l) => typeof l.value === 'object' && l.value !== null && !Array.isArray(l.value),
    );
    expect(objects.length).toBeGreaterThan(20);
    for (const { path } of objects) {
      for (const key of RESERVED) {
        const value = setAt(clone(RICH), [...path, key], JSON.parse('{"polluted": true, "toString": 1}'));
        const text = JSON.stringify(value);
        expect(text).toContain(`"${key}":`);
        for (const input of [value, text]) {
          const r = parseGraph(input);
          expect(r.ok).toBe(false);
          expect(r.diagnostics.filter((d) => d.code === 'reserved-key').map((d) => d.jsonPath)).toEqual([
            [...path, key],
          ]);
          checkWellFormed(r, value);
        }
      }
    }
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
    expect(globalChanges(baseline)).toEqual([]);
  });

  it('as ids, group ids, parameter, port and setting names are refused or compile without throwing', () => {
    const names = [...RESERVED, 'toString', 'hasOwnProperty', 'valueOf', '__defineGetter__', 'isPrototypeOf'];
    for (const name of names) {
      const doc = {
        format: 'texgraph/1',
        nodes: [
          { id: name, type: 'code', position: [0, 0], params: { [name]: 1 }, code: 'float f(float x) { return x; }' },
          { id: 'g', type: 'group', group: name, position: [0, 0], params: {}, settings: { [name]: name } },
          { id: 'out', type: 'output/surface', position: [0, 0], params: {} },
        ],
        edges: [
          { id: name, from: { node: name, port: 'out' }, to: { node: 'g', port: name } },
          { id: 'e2', from: { node: 'g', port: name }, to: { node: 'out', port: 'color' } },
        ],
        groups: JSON.parse(
          `{"${name}": ${JSON.stringify({
            id: name,
            name,
            inputs: [{ name, type: 'float' }],
            outputs: [{ name, type: 'vec4' }],
            nodes: [
              { id: name, type: 'group/input', position: [0, 0], params: {} },
              { id: 'o', type: 'group/output', position: [0, 0], params: {} },
            ],
            edges: [],
          })}}`,
        ),
      };
      for (const input of [doc, JSON.stringify(doc)]) {
        const r = parseGraph(input);
        checkWellFormed(r, doc);
        checkAccepted(r);
        if ((RESERVED as readonly string[]).includes(name)) expect(r.ok).toBe(false);
      }
    }
    expect(globalChanges(baseline)).toEqual([]);
  });
});

describe('100,000 nodes', () => {
  const N = 100_000;
  const node = (id: string, type: string, extra: object = {}) => ({ id, type, position: [0, 0], params: {}, ...extra });
  const text = (nodes: object[], edges: object[] = [], groups: object = {}) =>
    JSON.stringify({ format: 'texgraph/1', nodes, edges, groups });
  const chain = () =>
    text(
      [
        node('p', 'input/position'),
        ...Array.from({ length: N - 2 }, (_, i) => node(`n${i}`, 'math/add', { params: { b: 0.5 } })),
        node('out', 'output/surface'),
      ],
      [
        { id: 'e0', from: { node: 'p', port: 'out' }, to: { node: 'n0', port: 'a' } },
        ...Array.from({ length: N - 3 }, (_, i) => ({
          id: `e${i + 1}`,
          from: { node: `n${i}`, port: 'out' },
          to: { node: `n${i + 1}`, port: 'a' },
        })),
        { id: 'eo', from: { node: `n${N - 3}`, port: 'out' }, to: { node: 'out', port: 'color' } },
      ],
    );

  it(`a valid chain of 100,000 nodes loads in under ${CPU_LIMIT_MS / 1000} s of CPU`, () => {
    const input = chain();
    const rss = process.memoryUsage().rss;
    const { result, ms } = parseWithin(input, CPU_LIMIT_MS);
    expect(result.ok).toBe(true);
    expect(result.diagnostics).toEqual([]);
    const grown = (process.memoryUsage().rss - rss) / 2 ** 20;
    console.log(
      `100,000-node chain (${(input.length / 2 ** 20).toFixed(1)} MiB of JSON): parseGraph ${ms.toFixed(0)} ms of CPU, RSS +${grown.toFixed(0)} MiB`,
    );
    expect(grown).toBeLessThan(1024);
  }, 60_000);

  const broken: Record<string, () => string> = {
    'unknown types': () => text(Array.from({ length: N }, (_, i) => node(`n${i}`, `plugin/t${i}`))),
    'output nodes': () => text(Array.from({ length: N }, (_, i) => node(`o${i}`, 'output/surface'))),
    'two-node cycles': () =>
      text(
        Array.from({ length: N }, (_, i) => node(`n${i}`, 'math/add')),
        Array.from({ length: N }, (_, i) => ({
          id: `e${i}`,
          from: { node: `n${i}`, port: 'out' },
          to: { node: `n${i ^ 1}`, port: 'a' },
        })),
      ),
    'one long cycle': () =>
      text(
        Array.from({ length: N }, (_, i) => node(`n${i}`, 'math/add')),
        Array.from({ length: N }, (_, i) => ({
          id: `e${i}`,
          from: { node: `n${i}`, port: 'out' },
          to: { node: `n${(i + 1) % N}`, port: 'a' },
        })),
      ),
    'one id': () => text(Array.from({ length: N }, () => node('a', 'math/add'))),
    'wires into one input': () =>
      text(
        [node('a', 'math/add'), ...Array.from({ length: N }, (_, i) => node(`n${i}`, 'input/uv'))],
        Array.from({ length: N }, (_, i) => ({
          id: `e${i}`,
          from: { node: `n${i}`, port: 'out' },
          to: { node: 'a', port: 'a' },
        })),
      ),
    'groups nested 100,000 deep': () => {
      const groups: Record<string, object> = {};
      for (let i = 0; i < N; i++)
        groups[`g${i}`] = {
          id: `g${i}`,
          name: 'g',
          inputs: [],
          outputs: [],
          nodes: i + 1 < N ? [node('inner', 'group', { group: `g${i + 1}` })] : [],
          edges: [],
        };
      return text([node('g', 'group', { group: 'g0' }), node('out', 'output/surface')], [], groups);
    },
  };
  for (const [name, make] of Object.entries(broken)) {
    it(`100,000 ${name} are refused in under ${CPU_LIMIT_MS / 1000} s of CPU with at most ${MAX_DIAGNOSTICS} bounded messages`, () => {
      const input = make();
      const { result } = parseWithin(input, CPU_LIMIT_MS);
      expect(result.ok).toBe(false);
      expect(result.diagnostics.length).toBeLessThanOrEqual(MAX_DIAGNOSTICS);
      const size = result.diagnostics.reduce((n, d) => n + d.message.length, 0);
      expect(size).toBeLessThan(500_000);
      checkWellFormed(result, JSON.parse(input));
    }, 60_000);
  }
});

describe('format versions', () => {
  it('a newer or unknown format is refused at "format" with what to do', () => {
    for (const format of [
      'texgraph/2',
      'texgraph/999999999',
      'texgraph/9999999999',
      'texgraph/1.5',
      'TEXGRAPH/1',
      'texgraph/01',
      '',
      1,
    ]) {
      const r = parseGraph({ ...RICH, format });
      expect(r.ok).toBe(false);
      expect(r.diagnostics).toHaveLength(1);
      expect(r.diagnostics[0].jsonPath).toEqual(['format']);
      expect(r.diagnostics[0].message).toMatch(/update texgraph|reads "texgraph\/0" to "texgraph\/1"/);
    }
  });
});
