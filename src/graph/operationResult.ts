/** The result of applying one operation, and helpers the operation files share. */
import type { GraphDocument, NodeInstance, Scope } from './types';
import type { Operation, OperationError } from './operation';
import { scopeGraph, scopeName, type ScopeGraph } from './scopeGraph';

/** The new document and the operations that undo the change (apply them in order), or why nothing changed. */
export type OperationResult =
  | { readonly ok: true; readonly doc: GraphDocument; readonly inverse: Operation[] }
  | { readonly ok: false; readonly error: OperationError };

/** A failed result. */
export function failed(code: string, message: string): { ok: false; error: OperationError } {
  return { ok: false, error: { code, message } };
}

/** A successful result. */
export function applied(doc: GraphDocument, inverse: Operation[]): OperationResult {
  return { ok: true, doc, inverse };
}

/** The graph of a scope, or the error for a scope that does not exist. */
export function graphOf(doc: GraphDocument, scope: Scope): ScopeGraph | { ok: false; error: OperationError } {
  const graph = scopeGraph(doc, scope);
  if (graph === undefined)
    return failed(
      'missing-scope',
      `group definition "${scope.kind === 'group' ? scope.id : ''}" does not exist, so nothing in it can change`,
    );
  return graph;
}

/** Whether graphOf failed. */
export function isFailure(
  value: ScopeGraph | { ok: false; error: OperationError },
): value is { ok: false; error: OperationError } {
  return 'ok' in value;
}

/** A node of a scope with its index, or the error naming what is missing where. */
export function nodeOf(
  graph: ScopeGraph,
  scope: Scope,
  id: string,
): { node: NodeInstance; index: number } | { ok: false; error: OperationError } {
  const index = graph.nodes.findIndex((n) => n.id === id);
  if (index < 0) return failed('missing-node', `node "${id}" does not exist in ${scopeName(scope)}`);
  return { node: graph.nodes[index], index };
}
