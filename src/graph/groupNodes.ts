/**
 * Grouping: nodes of a scope move into a new group definition and one instance takes
 * their place. Each outside output wired into the selection becomes one interface input
 * (as Blender does: several inner inputs fed by the same output share it, when they take
 * it as the same type), named after the first inner input it feeds; each inner output
 * wired to the outside becomes one interface output named after that output. Inner nodes
 * keep their positions and ids; crossing wires keep their ids, on the outside or, for a
 * shared input's other wires, inside (so ungrouping gives them back).
 */
import type { Edge, GraphDocument, InterfacePort, NodeInstance, PortType, Scope } from './types';
import { GROUP_INPUT_TYPE, GROUP_OUTPUT_TYPE, GROUP_TYPE, ID_PATTERN, OUTPUT_TYPE } from './types';
import type { OperationContext } from './operation';
import type { PortResolver, ResolvedPorts } from './portResolver';
import { isPortsError } from './portResolver';
import { isPortType, portCompatible } from './portCompatible';
import { isReservedKey } from './reservedKeys';
import { newId } from './newId';
import { nodesCentre } from './nodesCentre';
import { restoreOperations } from './restoreOperations';
import { groupDefinition, scopeName, withScopeGraph } from './scopeGraph';
import { applied, failed, graphOf, isFailure, type OperationResult } from './operationResult';

/** How far the group's input and output nodes sit left and right of the grouped nodes. */
const IO_MARGIN = 240;

/** The options of a 'group' operation. */
export interface GroupRequest {
  readonly scope: Scope;
  readonly nodes: readonly string[];
  readonly group?: string;
  readonly instance?: string;
  readonly name?: string;
}

/** Groups nodes of a scope (see the file comment). */
export function groupNodes(doc: GraphDocument, request: GroupRequest, context: OperationContext): OperationResult {
  const { scope } = request;
  const resolve = context.resolvePorts;
  if (!resolve)
    return failed(
      'needs-ports',
      'grouping needs the port types of the grouped nodes: pass resolvePorts in the operation context',
    );
  const graph = graphOf(doc, scope);
  if (isFailure(graph)) return graph;
  if (!Array.isArray(request.nodes) || request.nodes.length === 0)
    return failed('empty-selection', 'cannot group: select at least one node');
  const selected = new Set(request.nodes);
  if (selected.size !== request.nodes.length) return failed('duplicate-node', 'cannot group: a node is listed twice');
  for (const id of request.nodes) {
    const node = graph.nodes.find((n) => n.id === id);
    if (!node) return failed('missing-node', `cannot group: node "${id}" does not exist in ${scopeName(scope)}`);
    if (node.type === GROUP_INPUT_TYPE || node.type === GROUP_OUTPUT_TYPE || node.type === OUTPUT_TYPE) {
      return failed(
        'not-groupable',
        `cannot group node "${id}": a ${node.type} node must stay where it is; leave it out of the selection`,
      );
    }
  }
  const groupId = request.group ?? newId(Object.keys(doc.groups), 'group');
  if (!ID_PATTERN.test(groupId) || isReservedKey(groupId))
    return failed(
      'invalid-id',
      `cannot group: group id "${groupId}" is not valid: use 1 to 64 letters, digits, "_" or "-"`,
    );
  if (groupDefinition(doc, groupId))
    return failed('duplicate-id', `cannot group: a group definition "${groupId}" already exists`);
  const instanceId =
    request.instance ??
    newId(
      graph.nodes.map((n) => n.id),
      'group',
    );
  if (!ID_PATTERN.test(instanceId)) return failed('invalid-id', `cannot group: node id "${instanceId}" is not valid`);
  if (graph.nodes.some((n) => n.id === instanceId))
    return failed('duplicate-id', `cannot group: node id "${instanceId}" is already used in ${scopeName(scope)}`);

  const between = nodesBetween(graph.edges, selected);
  if (between.length > 0) {
    return failed(
      'cycle',
      `cannot group: ${between.map((id) => `"${id}"`).join(', ')} ${between.length === 1 ? 'is' : 'are'} fed by the selection and feed it, so the group would depend on itself: add ${between.length === 1 ? 'it' : 'them'} to the selection or leave out the nodes on one side`,
    );
  }
  const inner = graph.nodes.filter((n) => selected.has(n.id));
  const typeOf = portTypes(doc, scope, graph.nodes, resolve);
  const inputs: InterfacePort[] = [];
  const outputs: InterfacePort[] = [];
  const inputOf = new Map<Edge, string>();
  const outputOf = new Map<string, string>();
  /** The interface input an outside output already feeds, with its type. */
  const inputOfSource = new Map<string, InterfacePort>();
  /** Entering wires after the first of a shared input: outside they go, inside they stay (same id). */
  const merged = new Set<Edge>();
  const sourceKey = (e: Edge) => `${e.from.node}\u0000${e.from.port}`;
  for (const e of graph.edges) {
    const fromInside = selected.has(e.from.node);
    const toInside = selected.has(e.to.node);
    if (toInside && !fromInside) {
      const type = interfaceType(
        typeOf(e.to.node, 'input', e.to.port),
        [typeOf(e.from.node, 'output', e.from.port)],
        'input',
      );
      const shared = inputOfSource.get(sourceKey(e));
      // the same type: the inner input converts from it exactly as it converted from the outside output
      if (shared && shared.type === type) {
        inputOf.set(e, shared.name);
        merged.add(e);
        continue;
      }
      const name = uniqueName(inputs, e.to.port);
      const target = inner.find((n) => n.id === e.to.node)!;
      const value = Object.hasOwn(target.params, e.to.port) ? target.params[e.to.port] : undefined;
      const port: InterfacePort = value === undefined ? { name, type } : { name, type, default: value };
      inputs.push(port);
      inputOf.set(e, name);
      if (!shared) inputOfSource.set(sourceKey(e), port);
    } else if (fromInside && !toInside && !outputOf.has(sourceKey(e))) {
      const name = uniqueName(outputs, e.from.port);
      const consumers = graph.edges
        .filter((o) => sourceKey(o) === sourceKey(e) && !selected.has(o.to.node))
        .map((o) => typeOf(o.to.node, 'input', o.to.port));
      outputs.push({ name, type: interfaceType(typeOf(e.from.node, 'output', e.from.port), consumers, 'output') });
      outputOf.set(sourceKey(e), name);
    }
  }

  const innerIds = new Set(inner.map((n) => n.id));
  const inputNode = freshId(innerIds, 'input');
  innerIds.add(inputNode);
  const outputNode = freshId(innerIds, 'output');
  const xs = inner.map((n) => n.position[0]);
  const centre = nodesCentre(inner);
  const ioNode = (id: string, type: string, x: number): NodeInstance => ({
    id,
    type,
    position: [x, centre[1]],
    params: {},
  });
  const internal = graph.edges.filter((e) => selected.has(e.from.node) && selected.has(e.to.node));
  const edgeIds = new Set(internal.map((e) => e.id));
  const freshEdge = (from: Edge['from'], to: Edge['to']): Edge => {
    const id = newId(edgeIds, 'e');
    edgeIds.add(id);
    return { id, from, to };
  };
  const innerEdges: Edge[] = [...internal];
  for (const [e, name] of inputOf) {
    // a wire that leaves the outside keeps its id inside
    if (merged.has(e) && !edgeIds.has(e.id)) {
      edgeIds.add(e.id);
      innerEdges.push({ id: e.id, from: { node: inputNode, port: name }, to: e.to });
    } else innerEdges.push(freshEdge({ node: inputNode, port: name }, e.to));
  }
  const wiredOut = new Set<string>();
  for (const e of graph.edges) {
    const key = sourceKey(e);
    const name = outputOf.get(key);
    if (name === undefined || wiredOut.has(key) || selected.has(e.to.node)) continue;
    wiredOut.add(key);
    innerEdges.push(freshEdge(e.from, { node: outputNode, port: name }));
  }
  const def = {
    id: groupId,
    name: request.name ?? 'Group',
    inputs,
    outputs,
    nodes: [
      ioNode(inputNode, GROUP_INPUT_TYPE, xs.reduce((a, b) => Math.min(a, b)) - IO_MARGIN),
      ...inner,
      ioNode(outputNode, GROUP_OUTPUT_TYPE, xs.reduce((a, b) => Math.max(a, b)) + IO_MARGIN),
    ],
    edges: innerEdges,
  };
  const instance: NodeInstance = { id: instanceId, type: GROUP_TYPE, group: groupId, position: centre, params: {} };

  const first = graph.nodes.findIndex((n) => selected.has(n.id));
  const nodes = graph.nodes.flatMap((n, i) => (i === first ? [instance] : selected.has(n.id) ? [] : [n]));
  const edges: Edge[] = [];
  for (const e of graph.edges) {
    const input = inputOf.get(e);
    const output = selected.has(e.to.node) ? undefined : outputOf.get(sourceKey(e));
    if (merged.has(e)) continue;
    if (input !== undefined) edges.push({ id: e.id, from: e.from, to: { node: instanceId, port: input } });
    else if (output !== undefined) edges.push({ id: e.id, from: { node: instanceId, port: output }, to: e.to });
    else if (!selected.has(e.from.node) && !selected.has(e.to.node)) edges.push(e);
  }
  const withDef: GraphDocument = { ...doc, groups: { ...doc.groups, [groupId]: def } };
  const result = withScopeGraph(withDef, scope, { nodes, edges });
  return applied(result, restoreOperations(doc, result, scope));
}

/** Nodes outside the selection that are reachable from it and reach it (grouping would make a cycle through them). */
function nodesBetween(edges: readonly Edge[], selected: ReadonlySet<string>): string[] {
  const reach = (forward: boolean) => {
    const seen = new Set<string>();
    const work = [...selected];
    while (work.length > 0) {
      const id = work.pop()!;
      for (const e of edges) {
        const [here, there] = forward ? [e.from.node, e.to.node] : [e.to.node, e.from.node];
        if (here === id && !selected.has(there) && !seen.has(there)) {
          seen.add(there);
          work.push(there);
        }
      }
    }
    return seen;
  };
  const after = reach(true);
  const before = reach(false);
  return [...after].filter((id) => before.has(id));
}

/** A name not yet used on one side of an interface: "p", then "p_2", "p_3", ... */
function uniqueName(ports: readonly InterfacePort[], name: string): string {
  let candidate = name;
  for (let k = 2; ports.some((p) => p.name === candidate); k++) candidate = `${name}_${k}`;
  return candidate;
}

/** `base` when free, otherwise a numbered variant. */
function freshId(taken: ReadonlySet<string>, base: string): string {
  return taken.has(base) ? newId(taken, base) : base;
}

/**
 * The interface type of a crossing wire: the inner port's type when it is concrete;
 * for a genType (or unknown) inner port, the first outer type that suits every outer
 * end, else float (which converts to every type).
 */
function interfaceType(
  inside: string | undefined,
  outside: readonly (string | undefined)[],
  side: 'input' | 'output',
): PortType {
  if (inside !== undefined && isPortType(inside)) return inside;
  const ends = outside.filter((t): t is string => t !== undefined);
  const fits = (candidate: PortType) =>
    ends.every((t) => (side === 'output' ? portCompatible(candidate, t) : portCompatible(t, candidate))) &&
    (inside === undefined ||
      (side === 'output' ? portCompatible(inside, candidate) : portCompatible(candidate, inside)));
  const candidates = ends.filter(isPortType);
  return candidates.find(fits) ?? 'float';
}

/** A lookup of declared port types, resolving each node once; undefined when unknown. */
function portTypes(doc: GraphDocument, scope: Scope, nodes: readonly NodeInstance[], resolve: PortResolver) {
  const cache = new Map<string, ResolvedPorts | undefined>();
  return (nodeId: string, side: 'input' | 'output', port: string): string | undefined => {
    if (!cache.has(nodeId)) {
      const node = nodes.find((n) => n.id === nodeId);
      let ports: ResolvedPorts | undefined;
      try {
        ports = node ? resolve(node, scope, doc) : undefined;
      } catch {
        ports = undefined;
      }
      cache.set(nodeId, ports);
    }
    const ports = cache.get(nodeId);
    if (!ports || isPortsError(ports)) return undefined;
    return (side === 'input' ? ports.inputs : ports.outputs).find((p) => p.name === port)?.type;
  };
}
