/** Setting one property of a node: a parameter, a setting, code, label, colour or preview mode. */
import * as v from 'valibot';
import type { GraphDocument, NodeInstance, ParamValue, Scope } from './types';
import type { Operation, PreviewMode } from './operation';
import { NodeSchema, ParamValueSchema } from './schema';
import { isReservedKey } from './reservedKeys';
import { withScopeGraph } from './scopeGraph';
import { applied, failed, graphOf, isFailure, nodeOf, type OperationResult } from './operationResult';

type OptionalField = 'label' | 'color' | 'code' | 'preview' | 'settings';

/** A node with an optional field set, or removed (not set to undefined) when `value` is undefined, so inverses restore it exactly. */
function withField<K extends OptionalField>(
  node: NodeInstance,
  key: K,
  value: NodeInstance[K] | undefined,
): NodeInstance {
  const copy: Partial<Record<OptionalField, unknown>> & NodeInstance = { ...node };
  if (value === undefined) delete copy[key];
  else copy[key] = value;
  return copy;
}

/** Replaces one node of a scope through `change`, which also names the inverse. */
function updateNode(
  doc: GraphDocument,
  scope: Scope,
  id: string,
  change: (node: NodeInstance) => { node: NodeInstance; inverse: Operation } | string,
): OperationResult {
  const graph = graphOf(doc, scope);
  if (isFailure(graph)) return graph;
  const found = nodeOf(graph, scope, id);
  if ('ok' in found) return found;
  const result = change(found.node);
  if (typeof result === 'string') return failed('invalid-value', result);
  const nodes = graph.nodes.map((n, i) => (i === found.index ? result.node : n));
  return applied(withScopeGraph(doc, scope, { nodes, edges: graph.edges }), [result.inverse]);
}

/** Sets (or, with undefined, clears back to the default) the value of an unconnected input or parameter. */
export function setParam(
  doc: GraphDocument,
  scope: Scope,
  id: string,
  name: string,
  value: ParamValue | undefined,
): OperationResult {
  return updateNode(doc, scope, id, (node) => {
    if (typeof name !== 'string' || name === '' || isReservedKey(name))
      return `cannot set parameter ${JSON.stringify(name)} of node "${id}": not a usable parameter name`;
    if (value !== undefined && !v.is(ParamValueSchema, value))
      return `cannot set parameter "${name}" of node "${id}": the value must be a finite number, boolean, string, array of numbers or colour ramp`;
    const { [name]: old, ...rest } = node.params;
    const params = value === undefined ? rest : { ...node.params, [name]: value };
    return {
      node: { ...node, params },
      inverse: { kind: 'setParam', scope, node: id, name, value: Object.hasOwn(node.params, name) ? old : undefined },
    };
  });
}

/** Sets (or clears) a structural setting. */
export function setSetting(
  doc: GraphDocument,
  scope: Scope,
  id: string,
  name: string,
  value: string | undefined,
): OperationResult {
  return updateNode(doc, scope, id, (node) => {
    if (typeof name !== 'string' || name === '' || isReservedKey(name))
      return `cannot set setting ${JSON.stringify(name)} of node "${id}": not a usable setting name`;
    if (value !== undefined && typeof value !== 'string')
      return `cannot set setting "${name}" of node "${id}": the value must be a string`;
    const settings = node.settings ?? {};
    const had = Object.hasOwn(settings, name);
    const { [name]: old, ...rest } = settings;
    // Clearing the last setting drops the field, so "no settings" round-trips.
    const next = value === undefined ? rest : { ...settings, [name]: value };
    const updated = withField(node, 'settings', Object.keys(next).length === 0 ? undefined : next);
    // A present but empty record cannot be rebuilt by setSetting itself: restore the node as it was.
    const inverse: Operation =
      node.settings !== undefined && Object.keys(node.settings).length === 0
        ? { kind: 'replaceNode', scope, node }
        : { kind: 'setSetting', scope, node: id, name, value: had ? old : undefined };
    return { node: updated, inverse };
  });
}

/** Sets (or clears) the GLSL of a code node. */
export function setCode(doc: GraphDocument, scope: Scope, id: string, code: string | undefined): OperationResult {
  return updateNode(doc, scope, id, (node) => {
    if (code !== undefined && typeof code !== 'string')
      return `cannot set the code of node "${id}": code must be a string`;
    return { node: withField(node, 'code', code), inverse: { kind: 'setCode', scope, node: id, code: node.code } };
  });
}

/** Sets (or clears) the label shown on a node. */
export function relabel(doc: GraphDocument, scope: Scope, id: string, label: string | undefined): OperationResult {
  return updateNode(doc, scope, id, (node) => {
    if (label !== undefined && typeof label !== 'string')
      return `cannot relabel node "${id}": the label must be a string`;
    return { node: withField(node, 'label', label), inverse: { kind: 'relabel', scope, node: id, label: node.label } };
  });
}

/** Sets (or clears back to the category colour) a node's colour "#rrggbb". */
export function recolour(doc: GraphDocument, scope: Scope, id: string, color: string | undefined): OperationResult {
  return updateNode(doc, scope, id, (node) => {
    if (color !== undefined && !/^#[0-9a-fA-F]{6}$/.test(color))
      return `cannot recolour node "${id}": ${JSON.stringify(color)} is not a colour "#rrggbb"`;
    return { node: withField(node, 'color', color), inverse: { kind: 'recolour', scope, node: id, color: node.color } };
  });
}

const PREVIEWS: readonly string[] = ['slice', 'raw', 'sphere', 'plot', 'off'];

/** Sets (or clears) a node's preview mode. */
export function setPreview(
  doc: GraphDocument,
  scope: Scope,
  id: string,
  preview: PreviewMode | undefined,
): OperationResult {
  return updateNode(doc, scope, id, (node) => {
    if (preview !== undefined && !PREVIEWS.includes(preview))
      return `cannot set the preview of node "${id}": use one of ${PREVIEWS.join(', ')}`;
    return {
      node: withField(node, 'preview', preview),
      inverse: { kind: 'setPreview', scope, node: id, preview: node.preview },
    };
  });
}

/** Replaces a node by another with the same id (restores exact earlier states; the editor's "reset node"). */
export function replaceNode(doc: GraphDocument, scope: Scope, node: NodeInstance): OperationResult {
  if (!v.is(NodeSchema, node))
    return failed('invalid-node', 'cannot replace node: the replacement is not a valid node');
  return updateNode(doc, scope, node.id, (old) => ({ node, inverse: { kind: 'replaceNode', scope, node: old } }));
}
