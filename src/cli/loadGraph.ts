/** Reads a graph file for a command: text -> parseGraph, with problems as file-named messages. */
import { readFile } from 'node:fs/promises';
import { basename } from 'node:path';
import { parseGraph } from '../compiler/parseGraph';
import type { Diagnostic } from '../graph/diagnostic';
import type { GraphDocument } from '../graph/types';
import { CliError, EXIT } from './exitCodes';
import { formatDiagnostic } from './formatDiagnostic';
import { readErrorReason } from './readErrorReason';

/** A parsed document and its warnings. */
export interface LoadedGraph {
  readonly file: string;
  readonly doc: GraphDocument;
  readonly warnings: readonly Diagnostic[];
}

/** Reads and parses `file`; throws a CliError listing every problem when it cannot be opened. */
export async function loadGraph(file: string): Promise<LoadedGraph> {
  let text: string;
  try {
    text = await readFile(file, 'utf8');
  } catch (e) {
    throw new CliError(`${file}: cannot read the graph: ${readErrorReason(e, 'graph file')}`, EXIT.input, true);
  }
  // Unknown node types are kept as placeholders: a graph with a node from a newer library
  // still renders whatever does not depend on it (the compiler names the node otherwise).
  const parsed = parseGraph(text, { keepUnknown: true });
  if (!parsed.ok)
    throw new CliError(parsed.diagnostics.map((d) => formatDiagnostic(file, d)).join('\n'), EXIT.input, true);
  return { file, doc: parsed.doc, warnings: parsed.diagnostics.filter((d) => d.severity === 'warning') };
}

/** A graph file's name without its folder and its .json or .texgraph extension (output names derive from it). */
export function graphName(path: string): string {
  return basename(path)
    .replace(/\.json$/i, '')
    .replace(/\.texgraph$/i, '');
}
