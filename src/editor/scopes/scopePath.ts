/**
 * Where a graph sits in the nesting the user sees: the group instance ids from the root
 * graph down (the same path the compiler's preview targets and PreviewService keys use).
 * A path names one instance chain; the graph shown there is its definition's, shared by
 * every instance of it.
 */
import { graphAtPath, type PathGraph } from '../../graph/pathGraph';
import type { GraphDocument } from '../../graph/types';

export { graphAtPath, type PathGraph };

/** Group instance ids from the root graph down; [] is the root graph. */
export type ScopePath = readonly string[];

/** The root graph's path. */
export const ROOT_PATH: ScopePath = [];

/** Whether two paths are equal. */
export function samePath(a: ScopePath, b: ScopePath): boolean {
  return a.length === b.length && a.every((id, i) => id === b[i]);
}

/** Whether `prefix` is `path` or one of its ancestors. */
export function isPrefix(prefix: ScopePath, path: ScopePath): boolean {
  return prefix.length <= path.length && prefix.every((id, i) => id === path[i]);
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
