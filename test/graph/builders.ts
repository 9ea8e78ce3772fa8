/** Small document builders for the graph tests. */
import type { Edge, GraphDocument, GroupDefinition, NodeInstance, ParamValue } from '../../src/graph/types';

/** A node with defaults for the fields a test does not care about. */
export function node(id: string, type: string, extra: Partial<NodeInstance> = {}): NodeInstance {
  return { id, type, position: [0, 0], params: {}, ...extra };
}

/** An edge "from.port -> to.port". */
export function edge(id: string, from: string, fromPort: string, to: string, toPort: string): Edge {
  return { id, from: { node: from, port: fromPort }, to: { node: to, port: toPort } };
}

/** A document from nodes, edges and groups. */
export function doc(
  nodes: NodeInstance[],
  edges: Edge[] = [],
  groups: Record<string, GroupDefinition> = {},
): GraphDocument {
  return { format: 'texgraph/1', nodes, edges, groups };
}

/** A valid little graph: position -> perlin -> ramp -> surface. */
export function noiseGraph(): GraphDocument {
  const params: Record<string, ParamValue> = { scale: 4 };
  return doc(
    [
      node('pos', 'input/position', { position: [0, 0] }),
      node('noise', 'noise/perlin3', { position: [200, 0], params }),
      node('ramp', 'color/ramp', { position: [400, 0] }),
      node('out', 'output/surface', { position: [600, 0] }),
    ],
    [
      edge('e1', 'pos', 'out', 'noise', 'p'),
      edge('e2', 'noise', 'out', 'ramp', 't'),
      edge('e3', 'ramp', 'out', 'out', 'color'),
    ],
  );
}
