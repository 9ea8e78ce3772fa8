/** Copy and paste of nodes as JSON text (works between tabs through the system clipboard). */
import { newId } from '../graph/newId';
import type { Edge, GraphDocument, GroupDefinition, NodeInstance } from '../graph/types';
import { union } from './geometry';
import { groupClosure } from './scopes/groupClosure';

/** The clipboard's JSON tag. */
export const CLIPBOARD_FORMAT = 'texgraph/clipboard';

/** Nodes and the edges among them, with the group definitions the group nodes among them use. */
export interface ClipboardData {
  readonly format: typeof CLIPBOARD_FORMAT;
  readonly nodes: readonly NodeInstance[];
  readonly edges: readonly Edge[];
  /** Definitions of the copied group nodes, nested ones included (so a paste into another document works). */
  readonly groups?: Readonly<Record<string, GroupDefinition>>;
}

/** The selected nodes and the edges between them; with `groups`, the definitions the copied group nodes need. */
export function copyNodes(
  nodes: readonly NodeInstance[],
  edges: readonly Edge[],
  ids: ReadonlySet<string>,
  groups?: Readonly<Record<string, GroupDefinition>>,
): ClipboardData {
  const picked = nodes.filter((n) => ids.has(n.id));
  const data: ClipboardData = {
    format: CLIPBOARD_FORMAT,
    nodes: picked,
    edges: edges.filter((e) => ids.has(e.from.node) && ids.has(e.to.node)),
  };
  const closure = groups ? groupClosure(groups, picked) : {};
  return Object.keys(closure).length ? { ...data, groups: closure } : data;
}

/** Reads clipboard text; null when it is not texgraph nodes. */
export function parseClipboard(text: string): ClipboardData | null {
  try {
    const v = JSON.parse(text) as Partial<ClipboardData>;
    if (v.format !== CLIPBOARD_FORMAT || !Array.isArray(v.nodes) || !Array.isArray(v.edges)) return null;
    if (v.groups !== undefined && (typeof v.groups !== 'object' || v.groups === null || Array.isArray(v.groups)))
      return null;
    return v as ClipboardData;
  } catch {
    return null;
  }
}

/**
 * Copies of clipboard nodes with fresh ids (never colliding with `existing`), moved so
 * their bounding box's top-left lands at `at`, with the edges among them re-pointed.
 */
export function instantiate(
  data: ClipboardData,
  existingNodes: Iterable<string>,
  existingEdges: Iterable<string>,
  at: readonly [number, number],
): { nodes: NodeInstance[]; edges: Edge[] } {
  const taken = new Set(existingNodes);
  const takenEdges = new Set(existingEdges);
  const ids = new Map<string, string>();
  const box = union(data.nodes.map((n) => ({ x: n.position[0], y: n.position[1], w: 0, h: 0 }))) ?? {
    x: 0,
    y: 0,
    w: 0,
    h: 0,
  };
  const nodes = data.nodes.map((n) => {
    const prefix = n.id.replace(/\d+$/, '') || 'n';
    const id = newId(taken, prefix);
    taken.add(id);
    ids.set(n.id, id);
    return { ...n, id, position: [n.position[0] - box.x + at[0], n.position[1] - box.y + at[1]] as const };
  });
  const edges = data.edges.flatMap((e) => {
    const from = ids.get(e.from.node),
      to = ids.get(e.to.node);
    if (!from || !to) return [];
    const id = newId(takenEdges, 'e');
    takenEdges.add(id);
    return [{ id, from: { node: from, port: e.from.port }, to: { node: to, port: e.to.port } }];
  });
  return { nodes, edges };
}

/** All node ids of a document's root graph (for fresh ids). */
export function rootIds(doc: GraphDocument): string[] {
  return doc.nodes.map((n) => n.id);
}
