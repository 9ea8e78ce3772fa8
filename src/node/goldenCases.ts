/**
 * The golden-image cases, discovered rather than listed: every graph file of a folder
 * (the graph output on the plane and on a sphere) and every library node (its first
 * output on the plane, driven by the texture position).
 */
import { readdir, readFile } from 'node:fs/promises';
import { basename, join } from 'node:path';
import { parseGraph } from '../compiler/parseGraph';
import type { Diagnostic } from '../graph/diagnostic';
import { OUTPUT_TYPE, type Edge, type GraphDocument, type NodeInstance } from '../graph/types';
import { libraryNodes } from '../nodes/library';
import { definitionPorts } from '../nodes/ports';
import type { RenderOptions } from './render';

/** One golden image to check: what to render and how. */
export interface GoldenCase {
  /** File-name-safe, unique: `<name>.<renderer>.png` is its golden. */
  readonly name: string;
  /** Where it comes from, for messages (a file, or "library node noise/perlin3"). */
  readonly origin: string;
  /** The document, or the reason it could not be read (the case then fails). */
  readonly doc: GraphDocument | null;
  readonly problems: readonly Diagnostic[];
  readonly options: RenderOptions;
}

/** Edge length of example-graph cases. */
export const GRAPH_CASE_SIZE = 128;
/** Edge length of library-node cases. */
export const NODE_CASE_SIZE = 64;

const safe = (s: string) => s.replace(/[^A-Za-z0-9_-]+/g, '-');

/** The goldens' manifest, which may share the folder with the case graphs. */
export const MANIFEST = 'manifest.json';

/** Whether JSON text is a list (an index of examples, say) rather than a document, which is always an object. */
function isList(text: string): boolean {
  try {
    return Array.isArray(JSON.parse(text));
  } catch {
    return false;
  }
}

/**
 * A case per graph file in `dir` (sorted), on the plane and on a sphere, named
 * `<prefix><file>[-sphere]`. Skipped: the manifest and JSON lists (an examples index);
 * a missing folder gives no cases.
 */
export async function graphCases(dir: string, prefix = ''): Promise<GoldenCase[]> {
  let names: string[];
  try {
    names = await readdir(dir);
  } catch (e) {
    if ((e as NodeJS.ErrnoException).code === 'ENOENT') return [];
    throw e;
  }
  const cases: GoldenCase[] = [];
  for (const file of names.filter((f) => f.endsWith('.json') && f !== MANIFEST).sort()) {
    const path = join(dir, file);
    const text = await readFile(path, 'utf8');
    if (isList(text)) continue;
    const parsed = parseGraph(text);
    const doc = parsed.ok ? parsed.doc : null;
    const name = prefix + safe(basename(file, '.json'));
    const size = { width: GRAPH_CASE_SIZE, height: GRAPH_CASE_SIZE, time: 0 };
    cases.push({ name, origin: path, doc, problems: parsed.diagnostics, options: { ...size, shape: 'slice' } });
    cases.push({
      name: `${name}-sphere`,
      origin: path,
      doc,
      problems: parsed.diagnostics,
      options: { ...size, shape: 'sphere', background: [0, 0, 0, 1] },
    });
  }
  return cases;
}

const DRIVEN: ReadonlySet<string> = new Set(['float', 'vec2', 'vec3', 'vec4', 'genType']);

/**
 * A document showing one library node: Position x 4 wired into its first numeric input
 * (the compiler's conversions fit it to float/vec2/vec4), other inputs at their defaults,
 * and an Output node so the document is complete.
 */
export function libraryNodeDocument(type: string): GraphDocument {
  const def = libraryNodes.find((d) => d.type === type);
  if (!def) throw new Error(`no library node ${type}`);
  const ports = definitionPorts(def);
  const nodes: NodeInstance[] = [
    { id: 'position', type: 'input/position', position: [0, 0], params: {} },
    { id: 'scale', type: 'math/multiply', position: [160, 0], params: { b: 4 } },
    { id: 'node', type, position: [320, 0], params: {} },
    { id: 'output', type: OUTPUT_TYPE, position: [480, 0], params: {} },
  ];
  const edges: Edge[] = [{ id: 'e0', from: { node: 'position', port: 'out' }, to: { node: 'scale', port: 'a' } }];
  const input = ports.inputs.find((p) => p.connectable && DRIVEN.has(p.type));
  if (input) edges.push({ id: 'e1', from: { node: 'scale', port: 'out' }, to: { node: 'node', port: input.name } });
  return { format: 'texgraph/1', name: `library node ${type}`, nodes, edges, groups: {} };
}

/** A case per library node except the graph output, named `node-<category>-<name>`. */
export function libraryCases(): GoldenCase[] {
  return libraryNodes
    .filter((d) => d.type !== OUTPUT_TYPE)
    .map((d) => ({
      name: `node-${safe(d.type)}`,
      origin: `library node ${d.type}`,
      doc: libraryNodeDocument(d.type),
      problems: [],
      options: {
        width: NODE_CASE_SIZE,
        height: NODE_CASE_SIZE,
        time: 0,
        shape: 'slice' as const,
        target: { kind: 'node' as const, node: 'node' },
      },
    }));
}
