/**
 * The ports the editor draws for a node instance, from the compiler's resolvePorts (library
 * signature, code node entry function, group interface). A code node whose text does not
 * resolve keeps its last good ports, so wires stay attached while the user types.
 */
import { ROOT } from '../graph/scopeGraph';
import type { GraphDocument, NodeInstance, Scope } from '../graph/types';
import { CODE_TYPE } from '../graph/types';
import { resolvePorts } from '../compiler/resolvePorts';
import type { InputPort, OutputPort } from '../nodes/ports';
import { isPlaceholderNode, portsFromWires } from './placeholderNode';

/** A node's inputs and outputs as shown. */
export interface ShownPorts {
  readonly inputs: readonly InputPort[];
  readonly outputs: readonly OutputPort[];
}

const EMPTY: ShownPorts = { inputs: [], outputs: [] };
const lastGoodCode = new Map<string, { code: string; ports: ShownPorts }>();

/** The ports of `node` (in `scope`) as the editor shows them; empty when they cannot be resolved. */
export function nodePortsOf(doc: GraphDocument, node: NodeInstance, scope: Scope = ROOT): ShownPorts {
  const result = resolvePorts(node, doc, scope);
  // a placeholder (unknown type) shows the ports its wires name, so they stay drawn and saved
  if (node.type !== CODE_TYPE)
    return result.ok ? result.ports : isPlaceholderNode(node) ? portsFromWires(doc, node, scope) : EMPTY;
  const code = node.code ?? '';
  // ids are unique per graph only: a group's inner graph may reuse one
  const key = scope.kind === 'root' ? node.id : `${scope.id}/${node.id}`;
  if (result.ok) {
    lastGoodCode.set(key, { code, ports: result.ports });
    return result.ports;
  }
  // after a reload there is no last good: the wires say which ports the code had
  return lastGoodCode.get(key)?.ports ?? portsFromWires(doc, node, scope);
}
