/**
 * Whether a structural change can alter the shader of one preview target: only changes
 * upstream of the target (along wires, through the group instances on its path) can, since
 * the compiler emits only what a target depends on. Anything unclear answers true: the
 * scheduler then recompiles and compares sources, which is always correct, only slower.
 */
import type { Edge, GraphDocument, NodeInstance } from '../../graph/types';
import { OUTPUT_TYPE } from '../../graph/types';
import type { DocumentChange, GraphChange } from './documentChange';

/** A preview target: a node's output at a group path, or the graph output. */
export interface TargetRef {
  readonly path: readonly string[];
  /** Node id; null for the graph output. */
  readonly node: string | null;
}

/** True when `change` may change the compiled source of `target` in `doc`. */
export function targetAffected(doc: GraphDocument, change: DocumentChange, target: TargetRef): boolean {
  if (!change.structural) return false;
  let nodes: readonly NodeInstance[] = doc.nodes;
  let edges: readonly Edge[] = doc.edges;
  let graphChange: GraphChange | undefined = change.root;
  for (let level = 0; level <= target.path.length; level++) {
    const focus =
      level < target.path.length ? target.path[level] : (target.node ?? nodes.find((n) => n.type === OUTPUT_TYPE)?.id);
    if (focus === undefined) return true;
    if (graphChange && graphChange.structural.size > 0 && upstreamHits(focus, edges, graphChange.structural))
      return true;
    if (level === target.path.length) break;
    const instance = nodes.find((n) => n.id === focus);
    const def = instance?.group !== undefined ? doc.groups[instance.group] : undefined;
    if (!def) return true;
    nodes = def.nodes;
    edges = def.edges;
    graphChange = change.groups.get(def.id);
  }
  return false;
}

/** Whether `focus` or any node upstream of it is in `changed`. */
function upstreamHits(focus: string, edges: readonly Edge[], changed: ReadonlySet<string>): boolean {
  if (changed.has(focus)) return true;
  const into = new Map<string, string[]>();
  for (const e of edges) {
    const list = into.get(e.to.node);
    if (list) list.push(e.from.node);
    else into.set(e.to.node, [e.from.node]);
  }
  const seen = new Set([focus]);
  const stack = [focus];
  while (stack.length > 0) {
    for (const from of into.get(stack.pop()!) ?? []) {
      if (seen.has(from)) continue;
      if (changed.has(from)) return true;
      seen.add(from);
      stack.push(from);
    }
  }
  return false;
}
