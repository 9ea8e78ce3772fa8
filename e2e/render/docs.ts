/** Small documents with outputs that can be predicted exactly (independent references for the pixel checks). */
import type { Edge, GraphDocument, NodeInstance } from '../../src/graph/types';

const node = (
  id: string,
  type: string,
  params: NodeInstance['params'] = {},
  extra: Partial<NodeInstance> = {},
): NodeInstance => ({ id, type, position: [0, 0], params, ...extra });
const edge = (from: string, to: string, port: string, fromPort = 'out'): Edge => ({
  id: `${from}.${fromPort}-${to}.${port}`,
  from: { node: from, port: fromPort },
  to: { node: to, port },
});
const doc = (nodes: NodeInstance[], edges: Edge[]): GraphDocument => ({
  format: 'texgraph/1',
  nodes,
  edges,
  groups: {},
});

/** Colour = texture position (x, y, z): a slice pixel at image (u, v-from-top) shows (u, 1 - v, 0). */
export function positionDoc(): GraphDocument {
  return doc([node('p', 'input/position'), node('out', 'output/surface')], [edge('p', 'out', 'color')]);
}

/** A constant number as grey. */
export function floatDoc(value: number): GraphDocument {
  return doc([node('f', 'input/float', { value }), node('out', 'output/surface')], [edge('f', 'out', 'color')]);
}

/** A constant colour, optionally displaced by a constant. */
export function colorDoc(color: readonly [number, number, number, number], displacement?: number): GraphDocument {
  const nodes = [node('c', 'input/color', { color: [...color] }), node('out', 'output/surface')];
  const edges = [edge('c', 'out', 'color')];
  if (displacement !== undefined) {
    nodes.push(node('d', 'input/float', { value: displacement }));
    edges.push(edge('d', 'out', 'displacement'));
  }
  return doc(nodes, edges);
}

/** Position through a code node `k` to the output. */
export function codeDoc(code: string): GraphDocument {
  return doc(
    [node('p', 'input/position'), node('k', 'code', {}, { code }), node('out', 'output/surface')],
    [edge('p', 'k', 'p'), edge('k', 'out', 'color')],
  );
}

/** Grey = animation time. */
export function timeDoc(): GraphDocument {
  return doc([node('t', 'input/time'), node('out', 'output/surface')], [edge('t', 'out', 'color')]);
}

/** The code node's function: position reversed (z, y, x). */
export const SWIZZLE = 'vec3 swizzle(vec3 p) {\n  return p.zyx;\n}';
/** Parses (so only the GLSL driver can reject it): returns a float where a vec3 is declared. */
export const BROKEN = 'vec3 swizzle(vec3 p) {\n  return p.x;\n}';

/**
 * A marble in the spirit of the design document's listings: veins = sin(x * 6 + 4 * fBm(4p))
 * through a colour ramp, and a little of the fBm as displacement.
 */
export function marbleDoc(): GraphDocument {
  return doc(
    [
      node('p', 'input/position'),
      node('s', 'coord/scale', { uniform_factor: 4 }),
      node('n', 'fractal/fbm', { octaves: 5 }),
      node(
        'm',
        'code',
        {},
        { code: 'float veins(vec3 p, float warp) {\n  return 0.5 + 0.5 * sin(p.x * 6.0 + 4.0 * warp);\n}' },
      ),
      node('r', 'color/ramp', {
        ramp: {
          interpolation: 'smooth',
          stops: [
            { pos: 0, color: [0.12, 0.1, 0.09, 1] },
            { pos: 0.45, color: [0.55, 0.5, 0.45, 1] },
            { pos: 1, color: [0.95, 0.93, 0.9, 1] },
          ],
        },
      }),
      node('d', 'math/multiply', { b: 0.06 }),
      node('out', 'output/surface'),
    ],
    [
      edge('p', 's', 'p'),
      edge('s', 'n', 'p'),
      edge('p', 'm', 'p'),
      edge('n', 'm', 'warp'),
      edge('m', 'r', 't'),
      edge('r', 'out', 'color'),
      edge('n', 'd', 'a'),
      edge('d', 'out', 'displacement'),
    ],
  );
}

/** A long chain for the cost checks: position -> scale -> fBm -> `adds` Add nodes -> output. */
export function chainDoc(adds: number): GraphDocument {
  const nodes: NodeInstance[] = [
    node('p', 'input/position'),
    node('s', 'coord/scale', { uniform_factor: 3 }),
    node('n', 'fractal/fbm', { octaves: 3 }),
  ];
  const edges: Edge[] = [edge('p', 's', 'p'), edge('s', 'n', 'p')];
  let prev = 'n';
  for (let i = 0; i < adds; i++) {
    const id = `a${i}`;
    nodes.push(node(id, 'math/add', { b: 0.001 * i }));
    edges.push(edge(prev, id, 'a'));
    prev = id;
  }
  nodes.push(node('out', 'output/surface'));
  edges.push(edge(prev, 'out', 'color'));
  return doc(nodes, edges);
}
