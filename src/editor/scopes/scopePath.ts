/**
 * Where a graph sits in the nesting the user sees: the group instance ids from the root
 * graph down (the same path the compiler's preview targets and PreviewService keys use).
 * A path names one instance chain; the graph shown there is its definition's, shared by
 * every instance of it.
 */
import type { Edge, GraphDocument, GroupDefinition, NodeInstance, Scope } from '../../graph/types';
import { GROUP_TYPE } from '../../graph/types';

/** Group instance ids from the root graph down; [] is the root graph. */
export type ScopePath = readonly string[];

/** The root graph's path. */
export const ROOT_PATH: ScopePath = [];

/** The graph a path shows. */
export interface PathGraph {
  readonly scope: Scope;
  readonly nodes: readonly NodeInstance[];
  readonly edges: readonly Edge[];
  /** The definition shown (absent at the root). */
  readonly group?: GroupDefinition;
}

/** Whether two paths are equal. */
export function samePath(a: ScopePath, b: ScopePath): boolean {
  return a.length === b.length && a.every((id, i) => id === b[i]);
}

/** Whether `prefix` is `path` or one of its ancestors. */
export function isPrefix(prefix: ScopePath, path: ScopePath): boolean {
  return prefix.length <= path.length && prefix.every((id, i) => id === path[i]);
}

/** The graph at a path, or null when an id on it is not a group instance of the graph above. */
export function graphAtPath(doc: GraphDocument, path: ScopePath): PathGraph | null {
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

/** The longest prefix of `path` that still names a graph (after an undo or a delete). */
export function validPrefix(doc: GraphDocument, path: ScopePath): ScopePath {
  for (let n = path.length; n > 0; n--) if (graphAtPath(doc, path.slice(0, n))) return path.slice(0, n);
  return ROOT_PATH;
}

/** The names along a path for the breadcrumb: the root, then each group's label or definition name. */
export function pathTitles(doc: GraphDocument, path: ScopePath): string[] {
  const titles = [doc.name && doc.name.trim() ? doc.name : 'Graph'];
  let nodes = doc.nodes;
  for (const id of path) {
    const node = nodes.find((n) => n.id === id);
    const group =
      node?.group !== undefined && Object.hasOwn(doc.groups, node.group) ? doc.groups[node.group] : undefined;
    if (!node || !group) break;
    titles.push(node.label && node.label.trim() ? node.label : group.name);
    nodes = group.nodes;
  }
  return titles;
}
