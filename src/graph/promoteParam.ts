/**
 * Promoting an inner node's parameter to a parameter of its group: a new interface input
 * (named after the parameter, its default the parameter's current value) wired from the
 * group/input node to that parameter. Each instance then shows it as a widget and holds
 * its own value, a uniform per instance, so editing it never recompiles; an instance that
 * sets nothing renders exactly as before.
 */
import type { GraphDocument, InterfacePort, ParamValue, PortType } from './types';
import { GROUP_INPUT_TYPE, ID_PATTERN } from './types';
import type { Operation } from './operation';
import { newId } from './newId';
import { groupDefinition, groupScope } from './scopeGraph';

/** What to promote: a parameter of node `node` inside definition `group`, with its port type and current value. */
export interface PromoteRequest {
  readonly group: string;
  readonly node: string;
  readonly param: string;
  readonly type: PortType;
  readonly value: ParamValue;
  /** The interface name (default: the parameter's name, numbered when taken). */
  readonly name?: string;
}

/** The operations that promote a parameter (one transaction), or why it cannot be promoted. */
export function promoteParamOps(
  doc: GraphDocument,
  request: PromoteRequest,
): { ops: Operation[]; name: string } | { error: string } {
  const def = groupDefinition(doc, request.group);
  if (!def) return { error: `cannot promote: group definition "${request.group}" does not exist` };
  const node = def.nodes.find((n) => n.id === request.node);
  if (!node) return { error: `cannot promote: node "${request.node}" is not inside group "${def.name}"` };
  if (def.edges.some((e) => e.to.node === node.id && e.to.port === request.param)) {
    return {
      error: `cannot promote "${request.param}" of "${node.id}": it is wired; disconnect it first or promote another parameter`,
    };
  }
  const scope = groupScope(def.id);
  const ops: Operation[] = [];
  let input = def.nodes.find((n) => n.type === GROUP_INPUT_TYPE);
  if (!input) {
    const id = newId(
      def.nodes.map((n) => n.id),
      'input',
    );
    const xs = def.nodes.map((n) => n.position[0]);
    input = {
      id,
      type: GROUP_INPUT_TYPE,
      position: [Math.min(node.position[0], ...xs) - 240, node.position[1]],
      params: {},
    };
    ops.push({ kind: 'addNode', scope, node: input });
  }
  const name = request.name ?? uniqueName(def.inputs, request.param);
  const port: InterfacePort = { name, type: request.type, default: request.value };
  const edgeId = newId(
    def.edges.map((e) => e.id),
    'e',
  );
  if (!ID_PATTERN.test(edgeId)) return { error: 'cannot promote: no free edge id' };
  ops.push(
    { kind: 'addInterfacePort', group: def.id, side: 'input', port },
    {
      kind: 'connect',
      scope,
      edge: { id: edgeId, from: { node: input.id, port: name }, to: { node: node.id, port: request.param } },
    },
  );
  return { ops, name };
}

/** `name` when no port has it, otherwise "name_2", "name_3", ... */
export function uniqueName(ports: readonly InterfacePort[], name: string): string {
  let candidate = name;
  for (let k = 2; ports.some((p) => p.name === candidate); k++) candidate = `${name}_${k}`;
  return candidate;
}
