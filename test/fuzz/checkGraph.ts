/**
 * What "a well-formed graph works" means, as checks shared by the random runs and the
 * regression fixtures: the document survives a JSON round trip through parseGraph with
 * no diagnostics, every target compiles without errors (the graph output in both stages,
 * every root node nothing consumes, and a node inside each group instance the root uses),
 * glslangValidator accepts every source, and the graph renders 8x8 through Mesa.
 */
import { isDeepStrictEqual } from 'node:util';
import { compile } from '../../src/compiler/compile';
import { parseGraph } from '../../src/compiler/parseGraph';
import type { CompileOptions } from '../../src/compiler/types';
import type { GraphDocument } from '../../src/graph/types';
import { validateGlslBatch, type GlslSource } from '../../src/node/glslang';
import { render } from '../../src/node/render';

/** A compiled source to validate, named for messages. */
export interface CompiledShader extends GlslSource {
  readonly label: string;
}

/** The compile requests a document is checked with. */
export function checkTargets(doc: GraphDocument): { label: string; options: CompileOptions }[] {
  const targets: { label: string; options: CompileOptions }[] = [
    { label: 'output', options: {} },
    { label: 'output (vertex)', options: { stage: 'vertex' } },
  ];
  const consumed = new Set(doc.edges.map((e) => e.from.node));
  for (const n of doc.nodes) {
    if (n.type !== 'output/surface' && !consumed.has(n.id))
      targets.push({ label: `node ${n.id}`, options: { target: { kind: 'node', node: n.id } } });
    const group = n.type === 'group' && n.group !== undefined ? doc.groups[n.group] : undefined;
    const inner = group?.nodes.find((m) => m.type !== 'group/input' && m.type !== 'group/output');
    if (inner)
      targets.push({
        label: `node ${n.id}/${inner.id}`,
        options: { target: { kind: 'node', node: inner.id, path: [n.id] } },
      });
  }
  return targets;
}

/** Parses and compiles every target; throws with the first problem, returns the sources otherwise. */
export function compileChecked(doc: GraphDocument): CompiledShader[] {
  const text = JSON.stringify(doc);
  const parsed = parseGraph(text);
  if (!parsed.ok || parsed.diagnostics.length)
    throw new Error(`parseGraph: ${parsed.diagnostics.map((d) => `${d.severity} ${d.code}: ${d.message}`).join('\n')}`);
  if (!isDeepStrictEqual(parsed.doc, JSON.parse(text))) throw new Error('parseGraph changed the document');
  const shaders: CompiledShader[] = [];
  for (const { label, options } of checkTargets(doc)) {
    const r = compile(doc, options);
    const errors = r.diagnostics.filter((d) => d.severity === 'error');
    if (errors.length || !r.source)
      throw new Error(
        `compile ${label}: ${errors.map((d) => `${d.code} (node ${d.node ?? '-'}): ${d.message}`).join('\n') || 'empty source'}`,
      );
    shaders.push({ label, source: r.source, stage: options.stage === 'vertex' ? 'vert' : 'frag' });
  }
  return shaders;
}

/** Throws when glslangValidator rejects any of `shaders`. */
export async function validateChecked(shaders: readonly CompiledShader[]): Promise<void> {
  const results = await validateGlslBatch(shaders);
  results.forEach((r, i) => {
    if (!r.ok)
      throw new Error(
        `glslangValidator rejects ${shaders[i].label}: ${r.errors.map((e) => `line ${e.line}: ${e.message}`).join('; ')}\n${numbered(shaders[i].source, r.errors[0]?.line ?? 0)}`,
      );
  });
}

/** Renders 8x8 on the slice or a sphere; throws on failure. */
export async function renderChecked(doc: GraphDocument, shape: 'slice' | 'sphere'): Promise<void> {
  const img = await render(doc, { width: 8, height: 8, shape });
  if (img.data.length !== 8 * 8 * 4) throw new Error(`render gave ${img.data.length} bytes for 8x8`);
}

/** Everything, for one document (fixtures, and shrinking a failure found in a batch). */
export async function checkDocument(doc: GraphDocument, shape: 'slice' | 'sphere' = 'slice'): Promise<void> {
  await validateChecked(compileChecked(doc));
  await renderChecked(doc, shape);
}

function numbered(source: string, around: number): string {
  const lines = source.split('\n');
  const from = Math.max(0, around - 4);
  return lines
    .slice(from, around + 3)
    .map((l, i) => `${from + i + 1}: ${l}`)
    .join('\n');
}
