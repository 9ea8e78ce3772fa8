/** Ports of the node kinds whose ports come from the document itself: group instances and a group's input/output nodes. */
import type { GraphDocument, NodeInstance, Scope } from './types';
import { GROUP_INPUT_TYPE, GROUP_OUTPUT_TYPE, GROUP_TYPE } from './types';
import type { ResolvedPorts } from './portResolver';

/**
 * Ports of a "group", "group/input" or "group/output" node; undefined for any other type
 * (so a full resolver can try this first and fall back to the library).
 */
export function resolveGroupPorts(node: NodeInstance, scope: Scope, doc: GraphDocument): ResolvedPorts | undefined {
  if (node.type === GROUP_TYPE) {
    const def =
      node.group === undefined ? undefined : Object.hasOwn(doc.groups, node.group) ? doc.groups[node.group] : undefined;
    if (def === undefined)
      return {
        error: `group node "${node.id}" refers to group definition "${node.group ?? ''}", which does not exist`,
      };
    return {
      inputs: def.inputs.map((p) => ({ name: p.name, type: p.type, connectable: true })),
      outputs: def.outputs.map((p) => ({ name: p.name, type: p.type })),
    };
  }
  if (node.type !== GROUP_INPUT_TYPE && node.type !== GROUP_OUTPUT_TYPE) return undefined;
  const def = scope.kind === 'group' && Object.hasOwn(doc.groups, scope.id) ? doc.groups[scope.id] : undefined;
  if (def === undefined) return { error: `${node.type} node "${node.id}" is only allowed inside a group definition` };
  // Inside, the interface is seen from the other side: group inputs are outputs of group/input.
  if (node.type === GROUP_INPUT_TYPE)
    return { inputs: [], outputs: def.inputs.map((p) => ({ name: p.name, type: p.type })) };
  return { inputs: def.outputs.map((p) => ({ name: p.name, type: p.type, connectable: true })), outputs: [] };
}
