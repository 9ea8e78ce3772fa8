// Small document builders for compiler tests.
import type {
  Edge,
  GraphDocument,
  GroupDefinition,
  InterfacePort,
  NodeInstance,
  ParamValue,
} from '../../src/graph/types';

/** A node instance with defaults for the fields tests do not care about. */
export function node(id: string, type: string, extra: Partial<Omit<NodeInstance, 'id' | 'type'>> = {}): NodeInstance {
  return { id, type, position: [0, 0], params: {}, ...extra };
}

/** A code node. */
export function codeNode(id: string, code: string, params: Record<string, ParamValue> = {}): NodeInstance {
  return node(id, 'code', { code, params });
}

/** An edge from `from` ("node.port") to `to` ("node.port"). */
export function edge(from: string, to: string, id = `${from}->${to}`): Edge {
  const [fn, fp] = from.split('.');
  const [tn, tp] = to.split('.');
  return { id: id.replace(/[^A-Za-z0-9_-]/g, '_'), from: { node: fn, port: fp }, to: { node: tn, port: tp } };
}

/** A document. */
export function doc(
  nodes: NodeInstance[],
  edges: Edge[] = [],
  groups: Record<string, GroupDefinition> = {},
): GraphDocument {
  return { format: 'texgraph/1', nodes, edges, groups };
}

/** A group definition. */
export function group(
  id: string,
  inputs: InterfacePort[],
  outputs: InterfacePort[],
  nodes: NodeInstance[],
  edges: Edge[],
): GroupDefinition {
  return { id, name: `Group ${id}`, inputs, outputs, nodes, edges };
}

/** Error diagnostics of a compile result, as "code:node" strings for readable assertions. */
export function errorsOf(result: {
  diagnostics: readonly { severity: string; code: string; node?: string }[];
}): string[] {
  return result.diagnostics.filter((d) => d.severity === 'error').map((d) => `${d.code}:${d.node ?? ''}`);
}
