/**
 * Editing a group's interface: add, remove, rename and reorder its ports, and replace a
 * whole definition. A port lives in three places: the definition's port list, the inner
 * wires on its group/input or group/output node, and the wires and values of every
 * instance (in the root graph and in other definitions). Rename and remove follow it to
 * all three, so no wire is left dangling. Inverses restore the document exactly: the old
 * definition, then each changed instance and wire where it was.
 */
import * as v from 'valibot';
import type { Edge, GraphDocument, GroupDefinition, InterfacePort, NodeInstance, ParamValue, Scope } from './types';
import { GROUP_INPUT_TYPE, GROUP_OUTPUT_TYPE, GROUP_TYPE } from './types';
import type { Operation } from './operation';
import { GroupSchema } from './schema';
import { issuesToDiagnostics } from './schemaIssues';
import { isReservedKey } from './reservedKeys';
import { allScopes, groupDefinition, scopeGraph, withScopeGraph } from './scopeGraph';
import { applied, failed, type OperationResult } from './operationResult';

/** Which list of an interface a port is on. */
export type InterfaceSide = 'input' | 'output';

const SIDES: readonly string[] = ['input', 'output'];

function portsOf(def: GroupDefinition, side: InterfaceSide): readonly InterfacePort[] {
  return side === 'input' ? def.inputs : def.outputs;
}

function withPorts(def: GroupDefinition, side: InterfaceSide, ports: readonly InterfacePort[]): GroupDefinition {
  return side === 'input' ? { ...def, inputs: ports } : { ...def, outputs: ports };
}

/** The definition and the port, or why the operation cannot name them. */
function find(
  doc: GraphDocument,
  group: string,
  side: InterfaceSide,
  name: string,
  what: string,
): { def: GroupDefinition; index: number } | OperationResult {
  const def = groupDefinition(doc, group);
  if (!def) return failed('missing-group', `cannot ${what}: group definition "${group}" does not exist`);
  if (!SIDES.includes(side))
    return failed('invalid-value', `cannot ${what}: side must be "input" or "output", got ${JSON.stringify(side)}`);
  const index = portsOf(def, side).findIndex((p) => p.name === name);
  if (index < 0) {
    const names =
      portsOf(def, side)
        .map((p) => `"${p.name}"`)
        .join(', ') || 'none';
    return failed(
      'missing-port',
      `cannot ${what}: group "${def.name}" has no ${side} "${name}" (its ${side}s: ${names})`,
    );
  }
  return { def, index };
}

function isResult(x: unknown): x is OperationResult {
  return typeof x === 'object' && x !== null && 'ok' in x;
}

/** Why `name` cannot name a port on `side` of `def` (other than `except`), or null. */
function nameProblem(def: GroupDefinition, side: InterfaceSide, name: unknown, except?: string): string | null {
  if (typeof name !== 'string' || name.trim() === '') return 'a port name must be a non-empty string';
  if (isReservedKey(name)) return `"${name}" is a reserved name: pick another`;
  if (name.length > 64) return 'a port name has at most 64 characters';
  if (portsOf(def, side).some((p) => p.name === name && p.name !== except))
    return `group "${def.name}" already has an ${side} "${name}": pick another name`;
  return null;
}

/** How an interface change treats one wire or one instance's values; null drops the wire. */
interface PortChange {
  /** The definition after the change, inner wires included. */
  readonly def: GroupDefinition;
  /** A wire touching an instance of the group: kept, changed or dropped (null). */
  readonly outerEdge: (edge: Edge, instance: string) => Edge | null;
  readonly params: (params: Readonly<Record<string, ParamValue>>) => Readonly<Record<string, ParamValue>>;
}

/**
 * Applies a change to a definition and to every instance of it, with the inverse:
 * the old definition back, then each changed scope's instances and wires restored.
 */
function changeInterface(doc: GraphDocument, old: GroupDefinition, change: PortChange): OperationResult {
  let next: GraphDocument = { ...doc, groups: { ...doc.groups, [old.id]: change.def } };
  const inverse: Operation[] = [{ kind: 'replaceGroup', group: old }];
  for (const scope of allScopes(doc)) {
    if (scope.kind === 'group' && scope.id === old.id) continue;
    const graph = scopeGraph(next, scope);
    if (!graph) continue;
    const instances = new Set(graph.nodes.filter((n) => n.type === GROUP_TYPE && n.group === old.id).map((n) => n.id));
    if (instances.size === 0) continue;
    const nodes = graph.nodes.map((n) => {
      if (!instances.has(n.id)) return n;
      const params = change.params(n.params);
      return params === n.params ? n : { ...n, params };
    });
    const edges: Edge[] = [];
    for (const e of graph.edges) {
      const instance = instances.has(e.to.node) ? e.to.node : instances.has(e.from.node) ? e.from.node : null;
      const kept = instance === null ? e : change.outerEdge(e, instance);
      if (kept) edges.push(kept);
    }
    const before = graph;
    next = withScopeGraph(next, scope, { nodes, edges });
    inverse.push(...restoreScope(before.nodes, before.edges, nodes, edges, scope));
  }
  return applied(next, inverse);
}

/** Operations that turn a scope's changed nodes and edges back (nodes keep their ids and places; edges are only changed or dropped). */
function restoreScope(
  beforeNodes: readonly NodeInstance[],
  beforeEdges: readonly Edge[],
  nodes: readonly NodeInstance[],
  edges: readonly Edge[],
  scope: Scope,
): Operation[] {
  const ops: Operation[] = [];
  nodes.forEach((n, i) => {
    if (n !== beforeNodes[i]) ops.push({ kind: 'replaceNode', scope, node: beforeNodes[i] });
  });
  const kept = new Set<Edge>();
  for (const e of edges) {
    if (beforeEdges.includes(e)) kept.add(e);
    else ops.push({ kind: 'disconnect', scope, edge: e.id });
  }
  // Ascending original indices: re-inserting in this order rebuilds the list exactly.
  beforeEdges.forEach((edge, index) => {
    if (!kept.has(edge)) ops.push({ kind: 'addEdge', scope, edge, index });
  });
  return ops;
}

/** Whether an inner wire ends on the interface port `name` of `side` (at the group/input or group/output node). */
function innerOnPort(def: GroupDefinition, side: InterfaceSide, name: string): (e: Edge) => boolean {
  const ioType = side === 'input' ? GROUP_INPUT_TYPE : GROUP_OUTPUT_TYPE;
  const io = new Set(def.nodes.filter((n) => n.type === ioType).map((n) => n.id));
  return side === 'input'
    ? (e) => io.has(e.from.node) && e.from.port === name
    : (e) => io.has(e.to.node) && e.to.port === name;
}

/** Whether an outer wire ends on the instance's port `name` of `side`. */
function outerOnPort(side: InterfaceSide, name: string): (e: Edge, instance: string) => boolean {
  return side === 'input'
    ? (e, instance) => e.to.node === instance && e.to.port === name
    : (e, instance) => e.from.node === instance && e.from.port === name;
}

/** A params record with `name` renamed to `to` (or dropped when `to` is null); the same object when it has no `name`. */
function renameKey(
  params: Readonly<Record<string, ParamValue>>,
  name: string,
  to: string | null,
): Readonly<Record<string, ParamValue>> {
  if (!Object.hasOwn(params, name)) return params;
  const out: Record<string, ParamValue> = {};
  for (const [k, value] of Object.entries(params)) {
    if (k !== name) out[k] = value;
    else if (to !== null) out[to] = value;
  }
  return out;
}

/** group/output nodes keep values of unconnected outputs under the port name: they follow the port too. */
function withOutputNodeParams(
  def: GroupDefinition,
  side: InterfaceSide,
  name: string,
  to: string | null,
): GroupDefinition {
  if (side !== 'output') return def;
  let changed = false;
  const nodes = def.nodes.map((n) => {
    if (n.type !== GROUP_OUTPUT_TYPE) return n;
    const params = renameKey(n.params, name, to);
    if (params === n.params) return n;
    changed = true;
    return { ...n, params };
  });
  return changed ? { ...def, nodes } : def;
}

/** Adds a port to a group's interface at `index` on its side (default: the end). */
export function addInterfacePort(
  doc: GraphDocument,
  group: string,
  side: InterfaceSide,
  port: InterfacePort,
  index?: number,
): OperationResult {
  const def = groupDefinition(doc, group);
  if (!def) return failed('missing-group', `cannot add a port: group definition "${group}" does not exist`);
  if (!SIDES.includes(side))
    return failed('invalid-value', `cannot add a port: side must be "input" or "output", got ${JSON.stringify(side)}`);
  const problem = nameProblem(def, side, port?.name);
  if (problem) return failed('invalid-name', `cannot add a port to group "${def.name}": ${problem}`);
  const ports = portsOf(def, side);
  const at = index ?? ports.length;
  if (!Number.isInteger(at) || at < 0 || at > ports.length)
    return failed(
      'bad-index',
      `cannot add port "${port.name}" at index ${at}: group "${def.name}" has ${ports.length} ${side}s`,
    );
  const next = withPorts(def, side, [...ports.slice(0, at), port, ...ports.slice(at)]);
  const parsed = v.safeParse(GroupSchema, next, { abortEarly: false });
  if (!parsed.success)
    return failed(
      'invalid-port',
      `cannot add port "${port.name}": ${issuesToDiagnostics(parsed.issues)
        .map((d) => d.message)
        .join('; ')}`,
    );
  return applied({ ...doc, groups: { ...doc.groups, [group]: next } }, [{ kind: 'replaceGroup', group: def }]);
}

/** Removes a port, every wire on it (inside the group and at each instance) and the instances' values for it. */
export function removeInterfacePort(
  doc: GraphDocument,
  group: string,
  side: InterfaceSide,
  name: string,
): OperationResult {
  const found = find(doc, group, side, name, `remove port "${name}"`);
  if (isResult(found)) return found;
  const { def, index } = found;
  const inner = innerOnPort(def, side, name);
  const outer = outerOnPort(side, name);
  const trimmed = withPorts(
    def,
    side,
    portsOf(def, side).filter((_, i) => i !== index),
  );
  const next = withOutputNodeParams({ ...trimmed, edges: def.edges.filter((e) => !inner(e)) }, side, name, null);
  return changeInterface(doc, def, {
    def: next,
    outerEdge: (e, instance) => (outer(e, instance) ? null : e),
    params: (params) => (side === 'input' ? renameKey(params, name, null) : params),
  });
}

/** Renames a port; its wires inside and at every instance, and the instances' values, follow. */
export function renameInterfacePort(
  doc: GraphDocument,
  group: string,
  side: InterfaceSide,
  name: string,
  to: string,
): OperationResult {
  const found = find(doc, group, side, name, `rename port "${name}"`);
  if (isResult(found)) return found;
  const { def, index } = found;
  if (to === name) return applied(doc, []);
  const problem = nameProblem(def, side, to, name);
  if (problem) return failed('invalid-name', `cannot rename port "${name}" of group "${def.name}": ${problem}`);
  const inner = innerOnPort(def, side, name);
  const outer = outerOnPort(side, name);
  const ports = portsOf(def, side).map((p, i) => (i === index ? { ...p, name: to } : p));
  const edges = def.edges.map((e) =>
    !inner(e) ? e : side === 'input' ? { ...e, from: { ...e.from, port: to } } : { ...e, to: { ...e.to, port: to } },
  );
  const next = withOutputNodeParams({ ...withPorts(def, side, ports), edges }, side, name, to);
  return changeInterface(doc, def, {
    def: next,
    outerEdge: (e, instance) =>
      !outer(e, instance)
        ? e
        : side === 'input'
          ? { ...e, to: { ...e.to, port: to } }
          : { ...e, from: { ...e.from, port: to } },
    params: (params) => (side === 'input' ? renameKey(params, name, to) : params),
  });
}

/** Moves a port to `index` on its side (the order the group node shows its ports in). */
export function moveInterfacePort(
  doc: GraphDocument,
  group: string,
  side: InterfaceSide,
  name: string,
  index: number,
): OperationResult {
  const found = find(doc, group, side, name, `move port "${name}"`);
  if (isResult(found)) return found;
  const { def, index: from } = found;
  const ports = portsOf(def, side);
  if (!Number.isInteger(index) || index < 0 || index >= ports.length)
    return failed(
      'bad-index',
      `cannot move port "${name}" to index ${index}: group "${def.name}" has ${ports.length} ${side}s`,
    );
  const rest = ports.filter((_, i) => i !== from);
  const next = withPorts(def, side, [...rest.slice(0, index), ports[from], ...rest.slice(index)]);
  return applied({ ...doc, groups: { ...doc.groups, [group]: next } }, [
    { kind: 'moveInterfacePort', group, side, name, index: from },
  ]);
}

/** Replaces a group definition by another with the same id (exact restores; updating instances from a saved definition). */
export function replaceGroup(doc: GraphDocument, group: GroupDefinition): OperationResult {
  const parsed = v.safeParse(GroupSchema, group, { abortEarly: false });
  if (!parsed.success)
    return failed(
      'invalid-group',
      `cannot replace group: ${issuesToDiagnostics(parsed.issues)
        .map((d) => d.message)
        .join('; ')}`,
    );
  const old = groupDefinition(doc, group.id);
  if (!old)
    return failed(
      'missing-group',
      `cannot replace group definition "${group.id}": it does not exist (add it with addGroup)`,
    );
  return applied({ ...doc, groups: { ...doc.groups, [group.id]: group } }, [{ kind: 'replaceGroup', group: old }]);
}
