/** The GLSL code nodes of a document at any depth: in the root graph and in every group definition (used or not). */
import type { GroupDefinition, NodeInstance, Scope } from '../graph/types';
import { CODE_TYPE, GROUP_TYPE } from '../graph/types';

/** A code node, where it is defined, and the first group path that shows it (null: no instance of its group is reachable). */
export interface CodeNodeRef {
  readonly scope: Scope;
  readonly node: string;
  /** What the user calls it: its label, else its id (and the group it is in). */
  readonly label: string;
  readonly path: readonly string[] | null;
  /** Its GLSL. */
  readonly code: string;
}

/** Every code node of a graph and its group definitions, root first, then each definition in key order. */
export function codeNodesOf(graph: {
  readonly nodes: readonly NodeInstance[];
  readonly groups?: Readonly<Record<string, GroupDefinition>>;
}): CodeNodeRef[] {
  const groups = graph.groups ?? {};
  const paths = instancePaths(graph.nodes, groups);
  const out: CodeNodeRef[] = [];
  for (const n of graph.nodes)
    if (n.type === CODE_TYPE)
      out.push({ scope: { kind: 'root' }, node: n.id, label: n.label || n.id, path: [], code: n.code ?? '' });
  for (const [id, def] of Object.entries(groups)) {
    for (const n of def.nodes ?? []) {
      if (n.type === CODE_TYPE)
        out.push({
          scope: { kind: 'group', id },
          node: n.id,
          label: `${n.label || n.id} (in group ${def.name || id})`,
          path: paths.get(id) ?? null,
          code: n.code ?? '',
        });
    }
  }
  return out;
}

/** The first instance path of each group definition reachable from the root (breadth first, each definition once). */
function instancePaths(
  nodes: readonly NodeInstance[],
  groups: Readonly<Record<string, GroupDefinition>>,
): Map<string, readonly string[]> {
  const paths = new Map<string, readonly string[]>();
  let level: { nodes: readonly NodeInstance[]; path: readonly string[] }[] = [{ nodes, path: [] }];
  while (level.length) {
    const next: typeof level = [];
    for (const { nodes: here, path } of level) {
      for (const n of here) {
        if (n.type !== GROUP_TYPE || n.group === undefined || paths.has(n.group) || !Object.hasOwn(groups, n.group))
          continue;
        const p = [...path, n.id];
        paths.set(n.group, p);
        next.push({ nodes: groups[n.group].nodes ?? [], path: p });
      }
    }
    level = next;
  }
  return paths;
}
