/**
 * The generated docs are up to date with the code (node definitions, the valibot file
 * schema), every thumbnail they show exists, and the JSON Schema accepts every example
 * and library document while rejecting what the app's own schema rejects.
 */
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import Ajv from 'ajv';
import * as v from 'valibot';
import { describe, expect, it } from 'vitest';
import { generatedDocs } from '../../docs/tools/generate';
import { documentJsonSchema } from '../../docs/tools/jsonSchema';
import { hasThumbnail, thumbnailPath } from '../../docs/tools/nodeReference';
import { compile } from '../../src/compiler/compile';
import { parseGraph } from '../../src/compiler/parseGraph';
import { StrictDocumentSchema } from '../../src/graph/schema';
import { libraryNodes } from '../../src/nodes/library';
import { libraryNodeDocument } from '../../src/node/goldenCases';

const ROOT = fileURLToPath(new URL('../../', import.meta.url));
const EXAMPLES = `${ROOT}public/examples/`;
const examples = readdirSync(EXAMPLES).filter((f) => f.endsWith('.json'));
const validate = new Ajv({ allErrors: true, strict: true }).compile(documentJsonSchema());

describe('generated docs', () => {
  it.each(Object.entries(generatedDocs()))('%s is up to date (run `npm run docs` and commit it)', (path, text) => {
    expect(readFileSync(ROOT + path, 'utf8')).toBe(text);
  });

  it('the node reference covers every library node, each with its thumbnail', () => {
    const reference = readFileSync(`${ROOT}docs/nodes.md`, 'utf8');
    for (const def of libraryNodes) {
      expect(reference).toContain(`\`${def.type}\``);
      if (!hasThumbnail(def)) continue;
      expect(reference).toContain(`../${thumbnailPath(def)}`);
      expect(existsSync(ROOT + thumbnailPath(def)), `${thumbnailPath(def)} (npm run golden:update makes it)`).toBe(true);
    }
  });
});

describe('graphs in the docs', () => {
  const pages = readdirSync(`${ROOT}docs`).filter((f) => f.endsWith('.md'));
  const graphs = pages.flatMap((page) =>
    [...readFileSync(`${ROOT}docs/${page}`, 'utf8').matchAll(/```json\n([\s\S]*?)```/g)]
      .map((m) => JSON.parse(m[1]) as { format?: string; nodes?: unknown[] })
      .filter((g) => g.format === 'texgraph/1' && (g.nodes?.length ?? 0) > 0)
      .map((g, i) => [`${page} #${i + 1}`, g] as const),
  );

  it('there are some', () => expect(graphs.length).toBeGreaterThan(0));

  it.each(graphs)('%s parses, compiles and fits the schema', (_, graph) => {
    const parsed = parseGraph(graph);
    expect(parsed.ok && parsed.diagnostics).toEqual([]);
    expect(compile((parsed as { doc: Parameters<typeof compile>[0] }).doc).diagnostics).toEqual([]);
    expect(validate(graph)).toBe(true);
  });
});

describe('docs/texgraph-1.schema.json', () => {
  it.each(examples)('accepts public/examples/%s', (file) => {
    const ok = validate(JSON.parse(readFileSync(EXAMPLES + file, 'utf8')));
    expect(validate.errors ?? []).toEqual([]);
    expect(ok).toBe(true);
  });

  it('accepts the document of every library node', () => {
    for (const def of libraryNodes) {
      if (def.category === 'output') continue;
      expect(validate(libraryNodeDocument(def.type)), def.type).toBe(true);
    }
  });

  it('rejects exactly what the app schema rejects, for broken variants of every example', () => {
    const breakers: ((d: Record<string, unknown>) => unknown)[] = [
      (d) => ({ ...d, format: 'texgraph/0' }),
      ({ format: _, ...d }) => d,
      ({ nodes: _, ...d }) => d,
      (d) => ({ ...d, surprise: true }),
      (d) => ({ ...d, nodes: (d.nodes as object[]).map((n, i) => (i === 0 ? { ...n, position: [1] } : n)) }),
      (d) => ({ ...d, nodes: (d.nodes as object[]).map((n, i) => (i === 0 ? { ...n, color: 'red' } : n)) }),
      (d) => ({ ...d, nodes: (d.nodes as object[]).map((n, i) => (i === 0 ? { ...n, params: { x: { interpolation: 'linear', stops: [] } } } : n)) }),
      (d) => ({ ...d, nodes: (d.nodes as object[]).map((n, i) => (i === 0 ? { ...n, params: { x: [1, 'a'] } } : n)) }),
      (d) => ({ ...d, nodes: (d.nodes as object[]).map((n, i) => (i === 0 ? { ...n, preview: 'cube' } : n)) }),
      (d) => ({ ...d, edges: [{ id: 'e', from: { node: 'a' }, to: { node: 'b', port: 'c' } }] }),
      (d) => ({ ...d, view: { x: 0, y: 0, zoom: 0 } }),
      (d) => ({ ...d, groups: { g: { id: 'g', name: 'G', inputs: [{ name: 'a', type: 'mat4' }], outputs: [], nodes: [], edges: [] } } }),
      // Valid changes must stay valid in both.
      (d) => ({ ...d, name: 'renamed' }),
      (d) => ({ ...d, nodes: (d.nodes as object[]).map((n, i) => (i === 0 ? { ...n, params: { x: { interpolation: 'smooth', stops: [{ pos: 0.5, color: [1, 0, 0, 1] }] } } } : n)) }),
    ];
    let rejected = 0;
    for (const file of examples) {
      const doc = JSON.parse(readFileSync(EXAMPLES + file, 'utf8')) as Record<string, unknown>;
      breakers.forEach((breakIt, k) => {
        const broken = breakIt(doc);
        const app = v.is(StrictDocumentSchema, broken);
        expect(validate(broken), `${file}, variant ${k}`).toBe(app);
        if (!app) rejected++;
      });
    }
    expect(rejected).toBe(examples.length * (breakers.length - 2));
  });
});
