/**
 * The operations that turn a document back into an earlier one, for changes confined to
 * one scope's nodes and edges plus group definitions other than the scope's own. Used as
 * the inverse of group and ungroup, whose effects are too many to invert by hand.
 *
 * Nodes and edges are compared by reference (operations keep untouched ones as they are)
 * and nodes and edges present in both must keep their relative order; then removing what
 * is new and re-inserting what is gone, at ascending original indices, rebuilds the
 * earlier lists exactly.
 */
import type { GraphDocument, Scope } from './types';
import type { Operation } from './operation';
import { groupDefinition, scopeGraph } from './scopeGraph';

/** Operations that turn `after` into `before` (see the file comment for when this holds). */
export function restoreOperations(before: GraphDocument, after: GraphDocument, scope: Scope): Operation[] {
  const b = scopeGraph(before, scope)!;
  const a = scopeGraph(after, scope)!;
  const ops: Operation[] = [];

  const beforeNodes = new Map(b.nodes.map((n) => [n.id, n]));
  const kept = new Set<string>();
  for (const n of a.nodes) {
    if (beforeNodes.get(n.id) === n) kept.add(n.id);
    else ops.push({ kind: 'removeNode', scope, node: n.id });
  }
  const beforeEdges = new Map(b.edges.map((e) => [e.id, e]));
  const keptEdges = new Set<string>();
  for (const e of a.edges) {
    const survivesNodes = kept.has(e.from.node) && kept.has(e.to.node);
    if (survivesNodes && beforeEdges.get(e.id) === e) keptEdges.add(e.id);
    else if (survivesNodes) ops.push({ kind: 'disconnect', scope, edge: e.id });
    // Otherwise the edge went with one of its nodes.
  }

  const own = scope.kind === 'group' ? scope.id : undefined;
  for (const id of Object.keys(after.groups)) {
    if (id !== own && groupDefinition(before, id) !== after.groups[id]) ops.push({ kind: 'removeGroup', group: id });
  }
  for (const id of Object.keys(before.groups)) {
    if (id !== own && groupDefinition(after, id) !== before.groups[id])
      ops.push({ kind: 'addGroup', group: before.groups[id] });
  }

  b.nodes.forEach((node, index) => {
    if (!kept.has(node.id)) ops.push({ kind: 'addNode', scope, node, index });
  });
  b.edges.forEach((edge, index) => {
    if (!keptEdges.has(edge.id)) ops.push({ kind: 'addEdge', scope, edge, index });
  });
  return ops;
}
