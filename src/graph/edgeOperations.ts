/** Wiring: connect (replacing the wire into an input), addEdge (exact restore) and disconnect. */
import * as v from 'valibot';
import type { Edge, GraphDocument, Scope } from './types';
import { ID_PATTERN } from './types';
import type { Operation, OperationContext } from './operation';
import { EdgeSchema } from './schema';
import { isPortsError } from './portResolver';
import { portCompatible } from './portCompatible';
import { scopeName, withScopeGraph, type ScopeGraph } from './scopeGraph';
import { applied, failed, graphOf, isFailure, type OperationResult } from './operationResult';

/** Checks an edge's shape, id and endpoints against a scope; an error message or null. */
function edgeProblem(graph: ScopeGraph, scope: Scope, edge: Edge): string | null {
  if (!v.is(EdgeSchema, edge))
    return 'an edge needs { id, from: { node, port }, to: { node, port } } with string values';
  if (!ID_PATTERN.test(edge.id)) return `edge id "${edge.id}" is not valid: use 1 to 64 letters, digits, "_" or "-"`;
  if (graph.edges.some((e) => e.id === edge.id))
    return `edge id "${edge.id}" is already used in ${scopeName(scope)}: pick a fresh id (newId)`;
  for (const end of [edge.from, edge.to]) {
    if (!graph.nodes.some((n) => n.id === end.node)) return `node "${end.node}" does not exist in ${scopeName(scope)}`;
  }
  return null;
}

/** Whether `to` reaches `from` along the scope's edges (so from -> to would close a cycle). */
function reaches(graph: ScopeGraph, start: string, goal: string): boolean {
  const seen = new Set([start]);
  const work = [start];
  while (work.length > 0) {
    const id = work.pop()!;
    if (id === goal) return true;
    for (const e of graph.edges) {
      if (e.from.node === id && !seen.has(e.to.node)) {
        seen.add(e.to.node);
        work.push(e.to.node);
      }
    }
  }
  return false;
}

/** Port and type check of a new wire when a resolver is at hand; an error message or null. */
function portProblem(
  doc: GraphDocument,
  graph: ScopeGraph,
  scope: Scope,
  edge: Edge,
  context: OperationContext,
): string | null {
  if (!context.resolvePorts) return null;
  const fromNode = graph.nodes.find((n) => n.id === edge.from.node)!;
  const toNode = graph.nodes.find((n) => n.id === edge.to.node)!;
  const fromPorts = context.resolvePorts(fromNode, scope, doc);
  const toPorts = context.resolvePorts(toNode, scope, doc);
  if (!fromPorts || isPortsError(fromPorts) || !toPorts || isPortsError(toPorts)) return null;
  const output = fromPorts.outputs.find((p) => p.name === edge.from.port);
  const input = toPorts.inputs.find((p) => p.name === edge.to.port);
  if (!output) return `node "${fromNode.id}" (${fromNode.type}) has no output "${edge.from.port}"`;
  if (!input) return `node "${toNode.id}" (${toNode.type}) has no input "${edge.to.port}"`;
  if (!input.connectable) return `input "${input.name}" of node "${toNode.id}" is a parameter and cannot take a wire`;
  if (!portCompatible(output.type, input.type))
    return `no conversion turns ${output.type} (output "${output.name}" of "${fromNode.id}") into ${input.type} (input "${input.name}" of "${toNode.id}")`;
  return null;
}

/** Wires an output to an input. An existing wire into that input is replaced in place; the inverse restores it. */
export function connect(doc: GraphDocument, scope: Scope, edge: Edge, context: OperationContext = {}): OperationResult {
  const graph = graphOf(doc, scope);
  if (isFailure(graph)) return graph;
  const problem = edgeProblem(graph, scope, edge) ?? portProblem(doc, graph, scope, edge, context);
  if (problem !== null)
    return failed(
      'invalid-edge',
      `cannot connect "${edge.from?.node}.${edge.from?.port}" to "${edge.to?.node}.${edge.to?.port}": ${problem}`,
    );
  const old = graph.edges.findIndex((e) => e.to.node === edge.to.node && e.to.port === edge.to.port);
  const rest: ScopeGraph = { nodes: graph.nodes, edges: graph.edges.filter((_, i) => i !== old) };
  if (reaches(rest, edge.to.node, edge.from.node)) {
    return failed(
      'cycle',
      `cannot connect "${edge.from.node}" to "${edge.to.node}": "${edge.to.node}" already feeds "${edge.from.node}", so the wire would make a cycle`,
    );
  }
  if (old < 0)
    return applied(withScopeGraph(doc, scope, { nodes: graph.nodes, edges: [...graph.edges, edge] }), [
      { kind: 'disconnect', scope, edge: edge.id },
    ]);
  const edges = graph.edges.map((e, i) => (i === old ? edge : e));
  const inverse: Operation[] = [
    { kind: 'disconnect', scope, edge: edge.id },
    { kind: 'addEdge', scope, edge: graph.edges[old], index: old },
  ];
  return applied(withScopeGraph(doc, scope, { nodes: graph.nodes, edges }), inverse);
}

/** Inserts an edge exactly as given at `index` (default: the end), replacing nothing. */
export function addEdge(doc: GraphDocument, scope: Scope, edge: Edge, index?: number): OperationResult {
  const graph = graphOf(doc, scope);
  if (isFailure(graph)) return graph;
  const problem = edgeProblem(graph, scope, edge);
  if (problem !== null) return failed('invalid-edge', `cannot add edge: ${problem}`);
  const at = index ?? graph.edges.length;
  if (!Number.isInteger(at) || at < 0 || at > graph.edges.length)
    return failed(
      'bad-index',
      `cannot add edge "${edge.id}" at index ${at}: ${scopeName(scope)} has ${graph.edges.length} edges`,
    );
  const edges = [...graph.edges.slice(0, at), edge, ...graph.edges.slice(at)];
  return applied(withScopeGraph(doc, scope, { nodes: graph.nodes, edges }), [
    { kind: 'disconnect', scope, edge: edge.id },
  ]);
}

/** Removes an edge by id. */
export function disconnect(doc: GraphDocument, scope: Scope, id: string): OperationResult {
  const graph = graphOf(doc, scope);
  if (isFailure(graph)) return graph;
  const index = graph.edges.findIndex((e) => e.id === id);
  if (index < 0) return failed('missing-edge', `edge "${id}" does not exist in ${scopeName(scope)}`);
  const edges = graph.edges.filter((_, i) => i !== index);
  return applied(withScopeGraph(doc, scope, { nodes: graph.nodes, edges }), [
    { kind: 'addEdge', scope, edge: graph.edges[index], index },
  ]);
}
