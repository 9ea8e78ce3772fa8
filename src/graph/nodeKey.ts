/**
 * One string key for a node at a group path (the group instance ids from the root graph
 * down; [] is the root graph): "path/of/groups|node". Previews, code editors and errors are
 * all kept under it, so no code parses one kind of key back into another.
 */

/** A node at a group path, as a map key. */
export type NodeKey = string;

/** The key of `node` in the graph at `path`. */
export function nodeKey(path: readonly string[], node: string): NodeKey {
  return `${path.join('/')}|${node}`;
}
