/**
 * Group definitions that travel with nodes: copying a group node copies its definition
 * and every definition nested in it; pasting (into this document or another, at any
 * depth) adds the ones the target lacks, reuses identical ones, and renames clashing ids.
 * Saved nodes ("My nodes") are inserted the same way.
 */
import type { GraphDocument, GroupDefinition, NodeInstance, Scope } from '../../graph/types';
import { GROUP_TYPE } from '../../graph/types';
import { newId } from '../../graph/newId';
import type { Operation } from '../../graph/operation';

/** The definitions `nodes` use, directly or through nesting, by id. */
export function groupClosure(
  groups: Readonly<Record<string, GroupDefinition>>,
  nodes: readonly NodeInstance[],
): Record<string, GroupDefinition> {
  const out: Record<string, GroupDefinition> = {};
  const work = [...nodes];
  while (work.length) {
    const n = work.pop()!;
    const id = n.type === GROUP_TYPE ? n.group : undefined;
    if (id === undefined || Object.hasOwn(out, id) || !Object.hasOwn(groups, id)) continue;
    out[id] = groups[id];
    work.push(...groups[id].nodes);
  }
  return out;
}

/** What inserting definitions into a document takes: the addGroup operations and the ids they ended up with. */
export interface GroupInsert {
  readonly ops: Operation[];
  /** Clipboard or saved id -> id in the document. */
  readonly ids: ReadonlyMap<string, string>;
}

/** A node with its group reference renamed. */
export function renameGroupRef(node: NodeInstance, ids: ReadonlyMap<string, string>): NodeInstance {
  if (node.type !== GROUP_TYPE || node.group === undefined) return node;
  const to = ids.get(node.group);
  return to === undefined || to === node.group ? node : { ...node, group: to };
}

/**
 * Operations adding `groups` to `doc` for nodes pasted into `target`, or why they cannot
 * go there (a definition pasted into itself would contain itself).
 */
export function insertGroups(
  doc: GraphDocument,
  groups: Readonly<Record<string, GroupDefinition>>,
  target: Scope,
  mark?: (def: GroupDefinition) => GroupDefinition,
): GroupInsert | string {
  const ids = new Map<string, string>();
  const taken = new Set(Object.keys(doc.groups));
  const incoming = Object.keys(groups);
  const fresh = (id: string) => {
    const to = newId(taken, `${id.replace(/\d+$/, '')}_`);
    taken.add(to);
    ids.set(id, to);
  };
  const reused = new Set<string>();
  for (const id of incoming) {
    const existing = Object.hasOwn(doc.groups, id) ? doc.groups[id] : undefined;
    const def = mark ? mark(groups[id]) : groups[id];
    if (!existing) ids.set(id, id);
    else if (sameDefinition(existing, def)) {
      ids.set(id, id);
      reused.add(id);
    }
  }
  for (const id of incoming) if (!ids.has(id)) fresh(id);
  // an identical definition is reused only when everything nested in it is reused too
  for (let changed = true; changed;) {
    changed = false;
    for (const id of [...reused]) {
      const nested = groups[id].nodes.flatMap((n) => (n.type === GROUP_TYPE && n.group !== undefined ? [n.group] : []));
      if (nested.every((g) => !ids.has(g) || ids.get(g) === g)) continue;
      reused.delete(id);
      fresh(id);
      changed = true;
    }
  }
  if (target.kind === 'group') {
    // reused ids only: a renamed copy is a new definition, and cannot be the target itself
    for (const id of incoming) {
      if (ids.get(id) === target.id)
        return `cannot paste group "${groups[id].name}" inside itself: a group cannot contain an instance of itself; paste it outside the group`;
    }
  }
  const ops: Operation[] = [];
  for (const id of incoming) {
    const to = ids.get(id)!;
    if (Object.hasOwn(doc.groups, to)) continue;
    const def = mark ? mark(groups[id]) : groups[id];
    ops.push({ kind: 'addGroup', group: { ...def, id: to, nodes: def.nodes.map((n) => renameGroupRef(n, ids)) } });
  }
  return { ops, ids };
}

/** Whether two definitions are the same data (JSON-equal). */
export function sameDefinition(a: GroupDefinition, b: GroupDefinition): boolean {
  return a === b || JSON.stringify(a) === JSON.stringify(b);
}
