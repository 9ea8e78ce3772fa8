/** Small documents for the Node renderer's tests, built from library nodes and code nodes. */
import type { Edge, GraphDocument, NodeInstance, ParamValue } from '../../src/graph/types';

type Spec = [id: string, type: string, params?: Record<string, ParamValue>, extra?: Partial<NodeInstance>];

/** A document from node specs and "from.port->to.port" wires. */
export function graph(nodes: Spec[], wires: string[]): GraphDocument {
  const edges: Edge[] = wires.map((w, i) => {
    const [from, to] = w.split('->');
    const [fn, fp] = from.split('.');
    const [tn, tp] = to.split('.');
    return { id: `e${i}`, from: { node: fn, port: fp }, to: { node: tn, port: tp } };
  });
  return {
    format: 'texgraph/1',
    nodes: nodes.map(([id, type, params, extra], i) => ({
      id,
      type,
      position: [i * 120, 0],
      params: params ?? {},
      ...extra,
    })),
    edges,
    groups: {},
  };
}

/** Output colour = the texture uv (red = u, green = v). */
export const uvGraph = graph(
  [
    ['uv', 'input/uv'],
    ['out', 'output/surface'],
  ],
  ['uv.out->out.color'],
);
