/**
 * Ungrouping: a group instance is replaced by the nodes and wires of its definition, and
 * the wires into and out of the instance are joined to the inner ports they led to (they
 * keep their ids). Inner nodes follow the instance: they are shifted by how far the
 * instance sits from their centre, which is zero right after grouping. Clashing ids are
 * renamed. The definition is removed when nothing else uses it.
 */
import type { Edge, GraphDocument, NodeInstance, ParamValue, PortRef, Scope } from './types';
import { GROUP_INPUT_TYPE, GROUP_OUTPUT_TYPE, GROUP_TYPE } from './types';
import { newId } from './newId';
import { nodesCentre } from './nodesCentre';
import { restoreOperations } from './restoreOperations';
import { groupUsers } from './groupDefinitions';
import { groupDefinition, groupScope, scopeName, withScopeGraph } from './scopeGraph';
import { applied, failed, graphOf, isFailure, nodeOf, type OperationResult } from './operationResult';

/** Replaces group instance `id` in `scope` by its contents (see the file comment). */
export function ungroupNode(doc: GraphDocument, scope: Scope, id: string): OperationResult {
  const graph = graphOf(doc, scope);
  if (isFailure(graph)) return graph;
  const found = nodeOf(graph, scope, id);
  if ('ok' in found) return found;
  const instance = found.node;
  if (instance.type !== GROUP_TYPE)
    return failed('not-a-group', `cannot ungroup node "${id}": it is a ${instance.type} node, not a group`);
  const def = instance.group === undefined ? undefined : groupDefinition(doc, instance.group);
  if (!def)
    return failed(
      'missing-group',
      `cannot ungroup node "${id}": its group definition "${instance.group ?? ''}" does not exist`,
    );
  if (scope.kind === 'group' && scope.id === def.id)
    return failed('recursive-group', `cannot ungroup node "${id}": group "${def.id}" contains itself`);

  const isIo = (n: NodeInstance) => n.type === GROUP_INPUT_TYPE || n.type === GROUP_OUTPUT_TYPE;
  const ioIds = new Set(def.nodes.filter(isIo).map((n) => n.id));
  const inputIds = new Set(def.nodes.filter((n) => n.type === GROUP_INPUT_TYPE).map((n) => n.id));
  const outputIds = new Set(def.nodes.filter((n) => n.type === GROUP_OUTPUT_TYPE).map((n) => n.id));
  const contents = def.nodes.filter((n) => !isIo(n));

  const takenNodes = new Set(graph.nodes.filter((n) => n.id !== id).map((n) => n.id));
  const rename = new Map<string, string>();
  for (const n of contents) {
    const fresh = takenNodes.has(n.id) ? newId(takenNodes, `${n.id}_`) : n.id;
    takenNodes.add(fresh);
    rename.set(n.id, fresh);
  }
  const mapRef = (ref: PortRef): PortRef => ({ node: rename.get(ref.node) ?? ref.node, port: ref.port });

  // Outer sources of the instance's inputs; unconnected inputs hand their value to the inner inputs they fed.
  const sourceOf = new Map<string, PortRef>();
  for (const e of graph.edges)
    if (e.to.node === id && e.from.node !== id && !sourceOf.has(e.to.port)) sourceOf.set(e.to.port, e.from);
  const handedValues = new Map<string, Record<string, ParamValue>>();
  for (const e of def.edges) {
    if (!inputIds.has(e.from.node) || ioIds.has(e.to.node) || sourceOf.has(e.from.port)) continue;
    const port = def.inputs.find((p) => p.name === e.from.port);
    const value = Object.hasOwn(instance.params, e.from.port) ? instance.params[e.from.port] : port?.default;
    if (value === undefined) continue;
    handedValues.set(e.to.node, { ...(handedValues.get(e.to.node) ?? {}), [e.to.port]: value });
  }

  const centre = nodesCentre(contents);
  const dx = instance.position[0] - centre[0];
  const dy = instance.position[1] - centre[1];
  const moved = contents.map((n) => {
    const newIdFor = rename.get(n.id)!;
    const values = handedValues.get(n.id);
    if (newIdFor === n.id && dx === 0 && dy === 0 && values === undefined) return n;
    const position = dx === 0 && dy === 0 ? n.position : ([n.position[0] + dx, n.position[1] + dy] as const);
    return { ...n, id: newIdFor, position, params: values ? { ...n.params, ...values } : n.params };
  });

  const takenEdges = new Set(graph.edges.map((e) => e.id));
  const freshEdgeId = (wanted: string) => {
    const fresh = takenEdges.has(wanted) ? newId(takenEdges, 'e') : wanted;
    takenEdges.add(fresh);
    return fresh;
  };
  const rewired: Edge[] = [];
  const extra: Edge[] = [];
  for (const e of graph.edges) {
    if (e.to.node === id && e.from.node === id) continue;
    if (e.to.node === id) {
      const targets = def.edges.filter(
        (d) => inputIds.has(d.from.node) && d.from.port === e.to.port && !ioIds.has(d.to.node),
      );
      // a shared input's other wires take their inner ids back (grouping kept them there)
      targets.forEach((t, k) => {
        if (k === 0) rewired.push({ id: e.id, from: e.from, to: mapRef(t.to) });
        else extra.push({ id: freshEdgeId(t.id), from: e.from, to: mapRef(t.to) });
      });
    } else if (e.from.node === id) {
      const inner = def.edges.find((d) => outputIds.has(d.to.node) && d.to.port === e.from.port);
      if (!inner) continue;
      if (!inputIds.has(inner.from.node)) rewired.push({ id: e.id, from: mapRef(inner.from), to: e.to });
      else {
        // A wire straight through the group: join the outer source to the outer target.
        const source = sourceOf.get(inner.from.port);
        if (source) rewired.push({ id: e.id, from: source, to: e.to });
      }
    } else rewired.push(e);
  }
  const internal = def.edges
    .filter((d) => !ioIds.has(d.from.node) && !ioIds.has(d.to.node))
    .map((d) => {
      const edgeId = freshEdgeId(d.id);
      const from = mapRef(d.from);
      const to = mapRef(d.to);
      return edgeId === d.id && from.node === d.from.node && to.node === d.to.node ? d : { id: edgeId, from, to };
    });

  const nodes = graph.nodes.flatMap((n, i) => (i === found.index ? moved : [n]));
  let result = withScopeGraph(doc, scope, { nodes, edges: [...rewired, ...extra, ...internal] });
  const stillUsed = groupUsers(result, def.id).some((u) => u.scope !== scopeName(groupScope(def.id)));
  if (!stillUsed) {
    const { [def.id]: _removed, ...groups } = result.groups;
    result = { ...result, groups };
  }
  return applied(result, restoreOperations(doc, result, scope));
}
