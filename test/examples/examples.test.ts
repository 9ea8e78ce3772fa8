// The example graphs of public/examples: each opens without a diagnostic, the menu index
// lists exactly the files there, every one compiles (graph output, vertex stage, and every
// output of every node, inside groups too) to GLSL that glslangValidator accepts, and
// each is laid out for a reader: data flowing left to right, no node covering another.
// Their pixels are checked by the golden-image suite, which discovers these files.
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { compile } from '../../src/compiler/compile';
import { parseGraph } from '../../src/compiler/parseGraph';
import { resolvePorts } from '../../src/compiler/resolvePorts';
import type { CompileTarget } from '../../src/compiler/types';
import { layoutGraph } from '../../src/editor/layout';
import type { Edge, GraphDocument, NodeInstance, Scope } from '../../src/graph/types';
import { GROUP_OUTPUT_TYPE, GROUP_TYPE, OUTPUT_TYPE } from '../../src/graph/types';
import { validateGlsl } from '../../src/node/glslang';

const DIR = join(__dirname, '../../public/examples');
const INDEX = join(DIR, '../examples.json');
const graphFiles = readdirSync(DIR)
  .filter((f) => f.endsWith('.json'))
  .sort();

interface IndexEntry {
  readonly file: string;
  readonly title: string;
  readonly description: string;
  readonly figure: string | null;
}

function load(file: string): GraphDocument {
  const parsed = parseGraph(readFileSync(join(DIR, file), 'utf8'));
  if (!parsed.ok) throw new Error(`${file}: ${parsed.diagnostics.map((d) => d.message).join('; ')}`);
  return parsed.doc;
}

/** Every (scope, node, output port, group path) a per-node preview can target in `doc`. */
function nodeTargets(doc: GraphDocument): { readonly label: string; readonly target: CompileTarget }[] {
  const targets: { label: string; target: CompileTarget }[] = [];
  const visit = (nodes: readonly NodeInstance[], scope: Scope, path: readonly string[]) => {
    for (const node of nodes) {
      const resolved = resolvePorts(node, doc, scope);
      if (!resolved.ok)
        throw new Error(
          `ports of ${[...path, node.id].join('/')} do not resolve: ${resolved.problems.map((p) => p.message).join('; ')}`,
        );
      for (const out of resolved.ports.outputs) {
        targets.push({
          label: `${[...path, node.id].join('/')}.${out.name}`,
          target: { kind: 'node', node: node.id, port: out.name, path },
        });
      }
      if (node.type === GROUP_TYPE && node.group) {
        const def = doc.groups[node.group];
        if (def) visit(def.nodes, { kind: 'group', id: def.id }, [...path, node.id]);
      }
    }
  };
  visit(doc.nodes, { kind: 'root' }, []);
  return targets;
}

/** The graphs of a document a reader sees: the root and each group definition's inner graph. */
function graphsOf(doc: GraphDocument): {
  readonly name: string;
  readonly nodes: readonly NodeInstance[];
  readonly edges: readonly Edge[];
  readonly sink: string;
}[] {
  return [
    { name: 'root', nodes: doc.nodes, edges: doc.edges, sink: OUTPUT_TYPE },
    ...Object.values(doc.groups).map((g) => ({
      name: `group ${g.id}`,
      nodes: g.nodes,
      edges: g.edges,
      sink: GROUP_OUTPUT_TYPE,
    })),
  ];
}

function expectValidGlsl(source: string, stage: 'frag' | 'vert', what: string): void {
  const result = validateGlsl(source, stage);
  expect(result.errors, `${what}\n${result.log}`).toEqual([]);
  expect(result.ok, what).toBe(true);
}

describe('examples index', () => {
  const index = JSON.parse(readFileSync(INDEX, 'utf8')) as unknown;

  it('lists exactly the graph files present, once each', () => {
    expect(Array.isArray(index)).toBe(true);
    const files = (index as IndexEntry[]).map((e) => e.file);
    expect(new Set(files).size).toBe(files.length);
    expect([...files].sort()).toEqual(graphFiles);
  });

  it('gives every entry a title, a description and a figure (or null)', () => {
    for (const entry of index as IndexEntry[]) {
      expect(Object.keys(entry).sort(), entry.file).toEqual(['description', 'figure', 'file', 'title']);
      expect(entry.title.trim(), entry.file).not.toBe('');
      expect(entry.description.trim().length, entry.file).toBeGreaterThan(20);
      expect(
        entry.figure === null || (typeof entry.figure === 'string' && entry.figure.trim() !== ''),
        entry.file,
      ).toBe(true);
    }
  });

  it('includes marble.json, the graph the editor opens with', () => {
    expect((index as IndexEntry[]).some((e) => e.file === 'marble.json')).toBe(true);
  });
});

describe.each(graphFiles)('example %s', (file) => {
  it('parses with parseGraph without errors or warnings', () => {
    const parsed = parseGraph(readFileSync(join(DIR, file), 'utf8'));
    expect(parsed.diagnostics).toEqual([]);
    expect(parsed.ok).toBe(true);
    if (parsed.ok) expect(parsed.doc.name?.trim(), 'a document name').toBeTruthy();
  });

  it('compiles the graph output, fragment and vertex stage, to GLSL that glslangValidator accepts', () => {
    const doc = load(file);
    const fragment = compile(doc);
    expect(fragment.diagnostics).toEqual([]);
    expect(fragment.source).toMatch(/^#version 300 es/);
    expectValidGlsl(fragment.source, 'frag', `${file}: output`);
    const vertex = compile(doc, { stage: 'vertex' });
    expect(vertex.diagnostics).toEqual([]);
    expectValidGlsl(vertex.source, 'vert', `${file}: output (vertex stage)`);
  });

  it('compiles every output of every node, inside groups too, to GLSL that glslangValidator accepts', () => {
    const doc = load(file);
    const targets = nodeTargets(doc);
    expect(targets.length).toBeGreaterThan(doc.nodes.length - 1);
    for (const { label, target } of targets) {
      const result = compile(doc, { target });
      expect(result.diagnostics, `${file}: ${label}`).toEqual([]);
      expectValidGlsl(result.source, 'frag', `${file}: ${label}`);
    }
  });

  it('has one sink per graph, and every node feeds it (nothing left dangling)', () => {
    const doc = load(file);
    for (const g of graphsOf(doc)) {
      const sinks = g.nodes.filter((n) => n.type === g.sink);
      expect(
        sinks.map((n) => n.type),
        `${file} ${g.name}`,
      ).toEqual([g.sink]);
      const feeds = new Set([sinks[0].id]);
      for (let grown = true; grown;) {
        grown = false;
        for (const e of g.edges) {
          if (feeds.has(e.to.node) && !feeds.has(e.from.node)) {
            feeds.add(e.from.node);
            grown = true;
          }
        }
      }
      expect(
        g.nodes.filter((n) => !feeds.has(n.id)).map((n) => n.id),
        `${file} ${g.name}: nodes that do not reach ${g.sink}`,
      ).toEqual([]);
    }
  });

  it('is laid out left to right in data-flow order, with no node covering another', () => {
    const doc = load(file);
    for (const g of graphsOf(doc)) {
      const at = new Map(g.nodes.map((n) => [n.id, n.position]));
      for (const e of g.edges) {
        const from = at.get(e.from.node)!;
        const to = at.get(e.to.node)!;
        expect(
          to[0] - from[0],
          `${file} ${g.name}: ${e.from.node} -> ${e.to.node} must flow right`,
        ).toBeGreaterThanOrEqual(200);
      }
      const rects = [...layoutGraph(doc, g.nodes, g.edges).values()].map((l) => ({ id: l.node.id, ...l.rect }));
      for (let i = 0; i < rects.length; i++) {
        for (let j = i + 1; j < rects.length; j++) {
          const a = rects[i];
          const b = rects[j];
          const overlap = a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
          expect(overlap, `${file} ${g.name}: ${a.id} and ${b.id} overlap`).toBe(false);
        }
      }
    }
  });
});

describe('what the examples show', () => {
  const incoming = (doc: GraphDocument, node: string, port: string) =>
    doc.edges.find((e) => e.to.node === node && e.to.port === port);

  it('a2 drives the output colour and displacement from the same harmonic series', () => {
    const doc = load('a2-harmonic-displacement.json');
    const output = doc.nodes.find((n) => n.type === OUTPUT_TYPE)!;
    expect(incoming(doc, output.id, 'color')).toBeDefined();
    expect(incoming(doc, output.id, 'displacement')).toBeDefined();
    const vertex = compile(doc, { stage: 'vertex' });
    expect(vertex.source).toContain('fbm');
  });

  it('fire animates: its output depends on the Time node', () => {
    const doc = load('fire.json');
    const source = compile(doc).source;
    expect(doc.nodes.some((n) => n.type === 'input/time')).toBe(true);
    expect(source).toMatch(/tg_time/);
    expect(compile(doc, { target: { kind: 'node', node: 'turbulence' } }).source).toMatch(/tg_time/);
  });

  it('the group and code-node examples use a group instance and a code node', () => {
    const group = load('group-turbulence.json');
    expect(
      group.nodes.some((n) => n.type === GROUP_TYPE && n.group !== undefined && group.groups[n.group] !== undefined),
    ).toBe(true);
    expect(compile(group).nodeLines.some((l) => l.kind === 'group')).toBe(true);
    const code = load('code-green-marble.json');
    expect(code.nodes.some((n) => n.type === 'code')).toBe(true);
    expect(compile(code).nodeLines.some((l) => l.kind === 'code')).toBe(true);
  });
});
