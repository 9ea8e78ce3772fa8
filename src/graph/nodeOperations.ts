/** Adding, removing and moving nodes. */
import * as v from 'valibot';
import type { GraphDocument, NodeInstance, Scope } from './types';
import { ID_PATTERN } from './types';
import type { Operation } from './operation';
import { NodeSchema } from './schema';
import { issuesToDiagnostics } from './schemaIssues';
import { isReservedKey } from './reservedKeys';
import { scopeName, withScopeGraph } from './scopeGraph';
import { applied, failed, graphOf, isFailure, nodeOf, type OperationResult } from './operationResult';

/** Inserts a node at `index` (default: the end). */
export function addNode(doc: GraphDocument, scope: Scope, node: NodeInstance, index?: number): OperationResult {
  const graph = graphOf(doc, scope);
  if (isFailure(graph)) return graph;
  const parsed = v.safeParse(NodeSchema, node, { abortEarly: false });
  if (!parsed.success)
    return failed(
      'invalid-node',
      `cannot add node: ${issuesToDiagnostics(parsed.issues)
        .map((d) => d.message)
        .join('; ')}`,
    );
  if (!ID_PATTERN.test(node.id) || isReservedKey(node.id))
    return failed(
      'invalid-id',
      `cannot add node: id "${node.id}" is not valid: use 1 to 64 letters, digits, "_" or "-"`,
    );
  const reserved = Object.keys(node.params)
    .concat(Object.keys(node.settings ?? {}))
    .find(isReservedKey);
  if (reserved !== undefined)
    return failed('reserved-key', `cannot add node "${node.id}": "${reserved}" is a reserved name: rename it`);
  if (graph.nodes.some((n) => n.id === node.id))
    return failed(
      'duplicate-id',
      `cannot add node: id "${node.id}" is already used in ${scopeName(scope)}: pick a fresh id (newId)`,
    );
  const at = index ?? graph.nodes.length;
  if (!Number.isInteger(at) || at < 0 || at > graph.nodes.length)
    return failed(
      'bad-index',
      `cannot add node "${node.id}" at index ${at}: ${scopeName(scope)} has ${graph.nodes.length} nodes`,
    );
  const nodes = [...graph.nodes.slice(0, at), node, ...graph.nodes.slice(at)];
  return applied(withScopeGraph(doc, scope, { nodes, edges: graph.edges }), [
    { kind: 'removeNode', scope, node: node.id },
  ]);
}

/** Removes a node and every edge touching it; the inverse puts all of them back where they were. */
export function removeNode(doc: GraphDocument, scope: Scope, id: string): OperationResult {
  const graph = graphOf(doc, scope);
  if (isFailure(graph)) return graph;
  const found = nodeOf(graph, scope, id);
  if ('ok' in found) return found;
  const inverse: Operation[] = [{ kind: 'addNode', scope, node: found.node, index: found.index }];
  const edges = graph.edges.filter((edge, index) => {
    const touches = edge.from.node === id || edge.to.node === id;
    // Ascending original indices: re-inserting in this order rebuilds the list exactly.
    if (touches) inverse.push({ kind: 'addEdge', scope, edge, index });
    return !touches;
  });
  const nodes = graph.nodes.filter((_, i) => i !== found.index);
  return applied(withScopeGraph(doc, scope, { nodes, edges }), inverse);
}

/** Moves a node to a new canvas position. */
export function moveNode(
  doc: GraphDocument,
  scope: Scope,
  id: string,
  position: readonly [number, number],
): OperationResult {
  const graph = graphOf(doc, scope);
  if (isFailure(graph)) return graph;
  const found = nodeOf(graph, scope, id);
  if ('ok' in found) return found;
  if (!Array.isArray(position) || position.length !== 2 || !position.every(Number.isFinite)) {
    return failed('invalid-value', `cannot move node "${id}": the position must be two finite numbers [x, y]`);
  }
  const nodes = graph.nodes.map((n, i) =>
    i === found.index ? { ...n, position: [position[0], position[1]] as const } : n,
  );
  return applied(withScopeGraph(doc, scope, { nodes, edges: graph.edges }), [
    { kind: 'moveNode', scope, node: id, position: found.node.position },
  ]);
}
