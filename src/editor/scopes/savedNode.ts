/**
 * A reusable node saved from a group ("My nodes"): the group's definition and the ones
 * nested in it, under a stable id and a version that grows each time it is saved again.
 * Plain JSON, so it goes into IndexedDB and into exported files as it is.
 */
import type { GroupDefinition } from '../../graph/types';
import { GROUP_TYPE } from '../../graph/types';

/** The file format tag of exported saved nodes. */
export const SAVED_NODES_FORMAT = 'texgraph/nodes' as const;

/** One saved node. */
export interface SavedNode {
  readonly id: string;
  readonly name: string;
  /** 1 when first saved, then one more on every save over it. */
  readonly version: number;
  readonly savedAt: number;
  /** The id (in `groups`) of the definition the node is. */
  readonly root: string;
  /** The definition and every definition nested in it, by id. */
  readonly groups: Readonly<Record<string, GroupDefinition>>;
  readonly description?: string;
}

/** What the app adds: My nodes (absent: no saving). */
export interface SavedNodesHost {
  /** Saves (or saves again) a group definition as a reusable node. */
  save(group: GroupDefinition): void;
  /** The saved node a definition came from, when there is one. */
  savedFor(group: GroupDefinition): SavedNode | undefined;
}

/** Why a value is not a usable saved node, or null. */
export function savedNodeProblem(value: unknown): string | null {
  if (typeof value !== 'object' || value === null) return 'not an object';
  const v = value as Partial<SavedNode>;
  if (typeof v.id !== 'string' || !v.id) return 'it has no id';
  if (typeof v.name !== 'string') return `node "${v.id}" has no name`;
  if (typeof v.version !== 'number' || !Number.isFinite(v.version)) return `node "${v.id}" has no version number`;
  if (
    typeof v.groups !== 'object' ||
    v.groups === null ||
    typeof v.root !== 'string' ||
    !Object.hasOwn(v.groups, v.root)
  )
    return `node "${v.id}" does not hold its group definition "${String(v.root)}"`;
  for (const [key, g] of Object.entries(v.groups)) {
    if (
      typeof g !== 'object' ||
      g === null ||
      g.id !== key ||
      !Array.isArray(g.nodes) ||
      !Array.isArray(g.edges) ||
      !Array.isArray(g.inputs) ||
      !Array.isArray(g.outputs)
    )
      return `node "${v.id}": group "${key}" is not a group definition`;
    for (const n of g.nodes) {
      if (n.type === GROUP_TYPE && (n.group === undefined || !Object.hasOwn(v.groups, n.group)))
        return `node "${v.id}": group "${key}" uses group "${String(n.group)}", which the file does not hold`;
    }
  }
  return null;
}
