/**
 * The graph shown at an instance path: the group instance ids from the root graph down,
 * as the editor's views, the compiler's preview targets and PreviewService keys use it.
 */
import type { Edge, GraphDocument, GroupDefinition, NodeInstance, Scope } from './types';
import { GROUP_TYPE } from './types';

/** The graph a path shows. */
export interface PathGraph {
  readonly scope: Scope;
  readonly nodes: readonly NodeInstance[];
  readonly edges: readonly Edge[];
  /** The definition shown (absent at the root). */
  readonly group?: GroupDefinition;
}

/** The graph at a path, or null when an id on it is not a group instance of the graph above. */
export function graphAtPath(doc: GraphDocument, path: readonly string[]): PathGraph | null {
  let graph: PathGraph = { scope: { kind: 'root' }, nodes: doc.nodes, edges: doc.edges };
  const seen = new Set<string>();
  for (const id of path) {
    const node = graph.nodes.find((n) => n.id === id);
    const groupId = node?.type === GROUP_TYPE ? node.group : undefined;
    const group = groupId !== undefined && Object.hasOwn(doc.groups, groupId) ? doc.groups[groupId] : undefined;
    // a definition that contains itself is reported by the compiler; the editor just stops there
    if (!group || seen.has(group.id)) return null;
    seen.add(group.id);
    graph = { scope: { kind: 'group', id: group.id }, nodes: group.nodes, edges: group.edges, group };
  }
  return graph;
}
