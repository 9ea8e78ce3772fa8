/**
 * How the app and the embedded editor read every document (autosave, Open, drop, share
 * link, examples, createEditor/setGraph): parseDocument with the editor's port checks,
 * keeping nodes of unknown types as placeholders (warnings, saved back unchanged) instead
 * of refusing a file that a newer version or a plug-in wrote.
 */
import { parseDocument, type ParseResult } from '../graph/parseDocument';
import type { PortResolver } from '../graph/portResolver';
import { scopeGraph } from '../graph/scopeGraph';
import { editorPortResolver } from '../session/EditorStore';
import { isPlaceholderNode } from '../session/placeholderNode';

/** The editor's resolver, except that unknown types are unknown (so parseDocument keeps them as placeholders). */
const readResolver: PortResolver = (node, scope, doc) =>
  isPlaceholderNode(node) ? undefined : editorPortResolver(node, scope, doc);

/** Parses JSON text or a value as the app opens it. */
export function readDocument(input: string | unknown): ParseResult {
  return parseDocument(input, { resolvePorts: readResolver, keepUnknown: true });
}

/** A sentence about the placeholders of a read document, or null when it has none. */
export function placeholderSummary(result: ParseResult): string | null {
  if (!result.ok || !result.placeholders?.length) return null;
  const list = result.placeholders;
  const doc = result.doc;
  const types = [
    ...new Set(list.map((p) => scopeGraph(doc, p.scope)?.nodes.find((n) => n.id === p.node)?.type ?? '?')),
  ];
  const n = list.length;
  return `${n} node${n > 1 ? 's have types' : ' has a type'} this version of texgraph does not know (${types.join(', ')}): kept as placeholder${n > 1 ? 's' : ''} and saved unchanged; what depends on ${n > 1 ? 'them' : 'it'} is not computed.`;
}
