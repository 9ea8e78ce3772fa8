/**
 * One graph of a document (the root graph or a group definition's inner graph) indexed
 * for compiling: nodes by id, incoming edges by input, resolved ports per node (lazily,
 * once), and where each thing sits in the JSON for diagnostics.
 */
import type { Diagnostic } from '../graph/diagnostic';
import type { Edge, GraphDocument, GroupDefinition, NodeInstance, Scope } from '../graph/types';
import { resolvePorts, type PortProblem, type ResolvedPorts } from './resolvePorts';
import { groupDefinition } from '../graph/scopeGraph';

/** A graph of the document, indexed. */
export interface IndexedGraph {
  readonly scope: Scope;
  readonly group?: GroupDefinition;
  readonly nodes: readonly NodeInstance[];
  readonly byId: ReadonlyMap<string, NodeInstance>;
  /** Index of a node in `nodes` (for JSON paths; error paths only, so built on first use). */
  nodeIndex(id: string): number;
  /**
   * Incoming edges of each node with connected inputs, one per input port, in edge-list
   * order (a node has a few inputs: an array is cheaper to build and scan than a map).
   */
  readonly incoming: ReadonlyMap<string, readonly Edge[]>;
  /** Index of an edge in the graph's edge list (error paths only). */
  edgeIndex(edge: Edge): number;
  /** ['groups', id] for a group definition, [] for the root. */
  readonly jsonBase: readonly (string | number)[];
  /** Problems found while indexing (duplicate ids, dangling edges, inputs fed twice), with the nodes they concern. */
  readonly problems: readonly GraphProblem[];
  /** The node's resolved ports, or null when they cannot be resolved (see portProblems). */
  ports(id: string): ResolvedPorts | null;
  portProblems(id: string): readonly PortProblem[];
}

/** An indexing problem and the existing nodes it concerns (reported only when one of them is compiled). */
export interface GraphProblem {
  readonly diagnostic: Diagnostic;
  readonly nodes: readonly string[];
}

const EMPTY: readonly Edge[] = [];
const ENDS = ['from', 'to'] as const;

// Documents are immutable, so an index built once serves every compile of the same
// document: the editor compiles one preview per node of a document after each edit.
const cache = new WeakMap<GraphDocument, Map<string, IndexedGraph>>();

/** The indexed graph of `scope` (cached per document object). Diagnostics found here carry no path; the caller adds it. */
export function indexedGraph(doc: GraphDocument, scope: Scope): IndexedGraph {
  let graphs = cache.get(doc);
  if (!graphs) cache.set(doc, (graphs = new Map()));
  const key = scope.kind === 'root' ? '' : `g:${scope.id}`;
  let graph = graphs.get(key);
  if (!graph) graphs.set(key, (graph = buildIndexedGraph(doc, scope)));
  return graph;
}

function buildIndexedGraph(doc: GraphDocument, scope: Scope): IndexedGraph {
  const group = scope.kind === 'group' ? groupDefinition(doc, scope.id) : undefined;
  const nodes = scope.kind === 'root' ? doc.nodes : (group?.nodes ?? []);
  const edges = scope.kind === 'root' ? doc.edges : (group?.edges ?? []);
  const jsonBase: (string | number)[] = scope.kind === 'root' ? [] : ['groups', scope.id];
  const problems: GraphProblem[] = [];
  const report = (diagnostic: Diagnostic, ...nodes: string[]) => problems.push({ diagnostic, nodes });
  const byId = new Map<string, NodeInstance>();
  for (let i = 0; i < nodes.length; i++) {
    const node = nodes[i];
    if (byId.has(node.id)) {
      report(
        {
          severity: 'error',
          code: 'duplicate-id',
          node: node.id,
          jsonPath: [...jsonBase, 'nodes', i, 'id'],
          message: `two nodes have the id "${node.id}"; ids must be unique within a graph: rename one`,
        },
        node.id,
      );
      continue;
    }
    byId.set(node.id, node);
  }
  const incoming = new Map<string, Edge[]>();
  for (let i = 0; i < edges.length; i++) {
    const edge = edges[i];
    for (const end of ENDS) {
      const ref = edge[end];
      if (byId.has(ref.node)) continue;
      report(
        {
          severity: 'error',
          code: 'missing-node',
          node: ref.node,
          jsonPath: [...jsonBase, 'edges', i, end, 'node'],
          message: `edge "${edge.id}" ${end === 'from' ? 'starts at' : 'ends at'} node "${ref.node}", which does not exist in this graph; delete the edge`,
        },
        edge.from.node,
        edge.to.node,
      );
    }
    let into = incoming.get(edge.to.node);
    if (!into) incoming.set(edge.to.node, (into = []));
    const previous = edgeOnPort(into, edge.to.port);
    if (previous) {
      report(
        {
          severity: 'error',
          code: 'duplicate-input',
          node: edge.to.node,
          port: edge.to.port,
          jsonPath: [...jsonBase, 'edges', i],
          message: `input "${edge.to.port}" of node "${edge.to.node}" is fed by two edges ("${previous.id}" and "${edge.id}"); an input takes one wire: delete one`,
        },
        edge.to.node,
      );
      continue;
    }
    into.push(edge);
  }
  const resolved = new Map<string, ResolvedPorts | readonly PortProblem[]>();
  const lookup = (id: string): ResolvedPorts | readonly PortProblem[] => {
    let hit = resolved.get(id);
    if (hit === undefined) {
      const node = byId.get(id);
      const result = node ? resolvePorts(node, doc, scope) : { ok: false as const, problems: [] };
      hit = result.ok ? result.ports : result.problems;
      resolved.set(id, hit);
    }
    return hit;
  };
  return {
    scope,
    group,
    nodes,
    byId,
    nodeIndex: (id) => nodes.indexOf(byId.get(id) as NodeInstance),
    incoming,
    edgeIndex: (edge) => edges.indexOf(edge),
    jsonBase,
    problems,
    ports: (id) => {
      const hit = lookup(id);
      return 'kind' in hit ? hit : null;
    },
    portProblems: (id) => {
      const hit = lookup(id);
      return 'kind' in hit ? [] : hit;
    },
  };
}

/** The incoming edges of a node, one per connected input (empty when none). */
export function incomingOf(graph: IndexedGraph, id: string): readonly Edge[] {
  return graph.incoming.get(id) ?? EMPTY;
}

/** The edge among `edges` that ends at input `port`. */
export function edgeOnPort(edges: readonly Edge[], port: string): Edge | undefined {
  for (let i = 0; i < edges.length; i++) if (edges[i].to.port === port) return edges[i];
  return undefined;
}
