/**
 * What changed between two documents, as the preview scheduler needs it: which nodes
 * changed structurally (their shader source may change) and which only in parameter
 * values (uniforms only), per graph. Documents are immutable, so unchanged parts are
 * usually the same objects and the comparison is cheap.
 */
import type { Edge, GraphDocument, GroupDefinition, NodeInstance, ParamValue } from '../../graph/types';

/** Changes inside one graph (the root or a group definition), by node id. */
export interface GraphChange {
  /** Added, removed or restructured nodes (type, code, settings, group, incoming wires, value shapes). */
  readonly structural: ReadonlySet<string>;
  /** Nodes whose parameter values changed without changing shape. */
  readonly params: ReadonlySet<string>;
}

/** The change between two documents. */
export interface DocumentChange {
  readonly root: GraphChange;
  /** Group definitions that changed, by id (structurally changed ones include those nesting a changed one). */
  readonly groups: ReadonlyMap<string, GraphChange>;
  /** Whether any shader source may have changed. */
  readonly structural: boolean;
  /** Whether any uniform value may have changed. */
  readonly params: boolean;
}

interface MutableChange {
  structural: Set<string>;
  params: Set<string>;
}

/** Compares two documents; `prev` null means everything is new. */
export function documentChange(prev: GraphDocument | null, next: GraphDocument): DocumentChange {
  const root = graphChange(prev?.nodes ?? [], prev?.edges ?? [], next.nodes, next.edges, prev === null);
  const groups = new Map<string, MutableChange>();
  const ids = new Set([...Object.keys(prev?.groups ?? {}), ...Object.keys(next.groups)]);
  const changedDefs = new Set<string>();
  for (const id of ids) {
    const a: GroupDefinition | undefined = prev?.groups[id];
    const b: GroupDefinition | undefined = next.groups[id];
    if (a === b) continue;
    if (!a || !b) {
      groups.set(id, { structural: new Set((a ?? b)!.nodes.map((n) => n.id)), params: new Set() });
      changedDefs.add(id);
      continue;
    }
    const change = graphChange(a.nodes, a.edges, b.nodes, b.edges, false);
    if (!sameInterface(a, b)) change.structural.add('\u0000interface');
    if (change.structural.size > 0) changedDefs.add(id);
    if (change.structural.size > 0 || change.params.size > 0) groups.set(id, change);
  }
  // A structural change inside a definition restructures every instance of it, and so
  // every definition holding such an instance, up to the root.
  for (let grew = changedDefs.size > 0; grew;) {
    grew = false;
    for (const [id, def] of Object.entries(next.groups)) {
      const hit = def.nodes.filter((n) => n.group !== undefined && changedDefs.has(n.group)).map((n) => n.id);
      if (hit.length === 0) continue;
      const change = groups.get(id) ?? { structural: new Set<string>(), params: new Set<string>() };
      const before = change.structural.size;
      for (const n of hit) change.structural.add(n);
      groups.set(id, change);
      if (!changedDefs.has(id) && change.structural.size > before) {
        changedDefs.add(id);
        grew = true;
      }
    }
  }
  for (const n of next.nodes) if (n.group !== undefined && changedDefs.has(n.group)) root.structural.add(n.id);
  let structural = root.structural.size > 0;
  let params = root.params.size > 0;
  for (const change of groups.values()) {
    structural ||= change.structural.size > 0;
    params ||= change.params.size > 0;
  }
  return { root, groups, structural, params };
}

function graphChange(
  prevNodes: readonly NodeInstance[],
  prevEdges: readonly Edge[],
  nextNodes: readonly NodeInstance[],
  nextEdges: readonly Edge[],
  fresh: boolean,
): MutableChange {
  const structural = new Set<string>();
  const params = new Set<string>();
  if (fresh) {
    for (const n of nextNodes) structural.add(n.id);
    return { structural, params };
  }
  const before = new Map(prevNodes.map((n) => [n.id, n]));
  const after = new Map(nextNodes.map((n) => [n.id, n]));
  for (const [id, b] of after) {
    const a = before.get(id);
    if (!a) structural.add(id);
    else if (a !== b) {
      if (!sameStructure(a, b)) structural.add(id);
      else if (a.params !== b.params && !sameParams(a.params, b.params)) params.add(id);
    }
  }
  for (const id of before.keys()) if (!after.has(id)) structural.add(id);
  if (prevEdges !== nextEdges) {
    const key = (e: Edge) => `${e.from.node}\u0000${e.from.port}\u0000${e.to.node}\u0000${e.to.port}`;
    const a = new Set(prevEdges.map(key));
    const b = new Set(nextEdges.map(key));
    // The input end's node gets a new expression; the output end's code is unchanged.
    for (const e of nextEdges) if (!a.has(key(e))) structural.add(e.to.node);
    for (const e of prevEdges) if (!b.has(key(e))) structural.add(e.to.node);
  }
  return { structural, params };
}

function sameStructure(a: NodeInstance, b: NodeInstance): boolean {
  if (a.type !== b.type || a.code !== b.code || a.group !== b.group) return false;
  if (a.settings !== b.settings && !sameStrings(a.settings ?? {}, b.settings ?? {})) return false;
  if (a.params === b.params) return true;
  // A value changing shape (a float becoming a vec3, a number becoming a ramp) may change
  // the emitted types, so it is treated as structural.
  const keys = new Set([...Object.keys(a.params), ...Object.keys(b.params)]);
  for (const k of keys) {
    const va = a.params[k];
    const vb = b.params[k];
    // Setting a value that was left at its default is the usual first slider move: not structural.
    if (va !== undefined && vb !== undefined && valueShape(va) !== valueShape(vb)) return false;
  }
  return true;
}

function valueShape(v: ParamValue): string {
  if (Array.isArray(v)) return `array${v.length}`;
  if (typeof v === 'object') return 'ramp';
  return typeof v;
}

function sameStrings(a: Readonly<Record<string, string>>, b: Readonly<Record<string, string>>): boolean {
  const ka = Object.keys(a);
  if (ka.length !== Object.keys(b).length) return false;
  return ka.every((k) => a[k] === b[k]);
}

function sameParams(a: Readonly<Record<string, ParamValue>>, b: Readonly<Record<string, ParamValue>>): boolean {
  const ka = Object.keys(a);
  if (ka.length !== Object.keys(b).length) return false;
  return ka.every((k) => a[k] === b[k] || JSON.stringify(a[k]) === JSON.stringify(b[k]));
}

function sameInterface(a: GroupDefinition, b: GroupDefinition): boolean {
  if (a.inputs === b.inputs && a.outputs === b.outputs) return true;
  return JSON.stringify([a.inputs, a.outputs]) === JSON.stringify([b.inputs, b.outputs]);
}
