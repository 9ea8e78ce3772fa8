// Compile time of a graph with groups nested five deep and 1,000 nodes in the document
// (root graph plus the five definitions). Level k's definition is a chain of library
// nodes with two instances of level k+1 in it, so the program the GPU runs calls 62 group
// instances (10 call sites); each definition is still emitted once. Also timed: a per-node preview
// target at the bottom of the nesting (a probe through five levels) and the uniform
// update of an edit to a parameter inside the deepest group (no compile).
// Target (issue 5): the whole graph under 10 ms.
import { compile } from '../src/compiler/compile';
import { uniformValues } from '../src/compiler/uniformValues';
import type { Edge, GraphDocument, GroupDefinition, NodeInstance } from '../src/graph/types';
import { nodeDefinition } from '../src/nodes/library';
import { definitionPorts } from '../src/nodes/ports';
import { timeRuns, type Bench, type Figure } from './bench';

const LIBRARY = ['math/add', 'math/multiply', 'math/sin', 'noise/perlin3', 'noise/simplex3', 'fractal/fbm', 'math/abs'];
const DEPTH = 5;
const TOTAL = 1000;
const PER_DEFINITION = 40;

interface Kind {
  readonly type: string;
  readonly input: string;
  readonly output: string;
}

function kinds(): Kind[] {
  return LIBRARY.flatMap((type) => {
    const def = nodeDefinition(type);
    if (!def) return [];
    const ports = definitionPorts(def);
    const input = ports.inputs.find((p) => p.connectable && ['float', 'vec3', 'genType'].includes(p.type));
    const output = ports.outputs.find((p) => ['float', 'vec3', 'genType'].includes(p.type));
    return input && output ? [{ type, input: input.name, output: output.name }] : [];
  });
}

const node = (id: string, type: string, extra: Partial<NodeInstance> = {}): NodeInstance => ({
  id,
  type,
  position: [0, 0],
  params: {},
  ...extra,
});
const wire = (id: string, from: string, fromPort: string, to: string, toPort: string): Edge => ({
  id,
  from: { node: from, port: fromPort },
  to: { node: to, port: toPort },
});

/** A chain of `count` nodes from `start`: library nodes, with group instances at the given positions. Returns nodes, edges and the last port. */
function chain(
  prefix: string,
  count: number,
  start: { node: string; port: string },
  instances: ReadonlyMap<number, string>,
  ks: readonly Kind[],
) {
  const nodes: NodeInstance[] = [];
  const edges: Edge[] = [];
  let prev = start;
  for (let i = 0; i < count; i++) {
    const id = `${prefix}${i}`;
    const group = instances.get(i);
    if (group) {
      nodes.push(node(id, 'group', { group }));
      edges.push(wire(`w${prefix}${i}`, prev.node, prev.port, id, 'x'));
      prev = { node: id, port: 'y' };
    } else {
      const k = ks[(i * 7 + prefix.length) % ks.length];
      nodes.push(node(id, k.type, { params: { [k.input === 'a' ? 'b' : 'scale']: 0.5 + (i % 5) * 0.1 } }));
      edges.push(wire(`w${prefix}${i}`, prev.node, prev.port, id, k.input));
      prev = { node: id, port: k.output };
    }
  }
  return { nodes, edges, last: prev };
}

/** Level `k` (1 = outermost): x -> chain with two instances of level k+1 -> y. */
function level(k: number, ks: readonly Kind[]): GroupDefinition {
  const inner = k < DEPTH ? `L${k + 1}` : undefined;
  const at = new Map<number, string>(
    inner
      ? [
          [10, inner],
          [25, inner],
        ]
      : [],
  );
  const body = chain('k', PER_DEFINITION - 2, { node: 'in', port: 'x' }, at, ks);
  return {
    id: `L${k}`,
    name: `Level ${k}`,
    inputs: [{ name: 'x', type: 'vec3' }],
    outputs: [{ name: 'y', type: 'float' }],
    nodes: [node('in', 'group/input'), ...body.nodes, node('out', 'group/output')],
    edges: [...body.edges, wire('wout', body.last.node, body.last.port, 'out', 'y')],
  };
}

/** The benchmark graph: five nested definitions and a root chain, 1,000 nodes in all. */
export function nestedGraph(): GraphDocument {
  const ks = kinds();
  const groups: Record<string, GroupDefinition> = {};
  for (let k = 1; k <= DEPTH; k++) groups[`L${k}`] = level(k, ks);
  const inDefinitions = Object.values(groups).reduce((n, g) => n + g.nodes.length, 0);
  const rootCount = TOTAL - inDefinitions - 2; // position and output
  const at = new Map<number, string>([
    [Math.floor(rootCount / 3), 'L1'],
    [Math.floor((2 * rootCount) / 3), 'L1'],
  ]);
  const body = chain('n', rootCount, { node: 'pos', port: 'out' }, at, ks);
  return {
    format: 'texgraph/1',
    nodes: [node('pos', 'input/position'), ...body.nodes, node('output', 'output/surface')],
    edges: [...body.edges, wire('color', body.last.node, body.last.port, 'output', 'color')],
    groups,
  };
}

/** Node count of the program as run: every instance expanded. */
function expandedCount(doc: GraphDocument): number {
  const size = (nodes: readonly NodeInstance[]): number =>
    nodes.reduce((n, x) => n + (x.type === 'group' && x.group ? size(doc.groups[x.group].nodes) : 1), 0);
  return size(doc.nodes);
}

const bench: Bench = {
  name: 'groups',
  run(): Figure[] {
    const doc = nestedGraph();
    const count = doc.nodes.length + Object.values(doc.groups).reduce((n, g) => n + g.nodes.length, 0);
    const result = compile(doc);
    if (!result.source)
      throw new Error(`the nested graph did not compile: ${result.diagnostics.map((d) => d.message).join('; ')}`);
    const functions = (result.source.match(/^void g\d+\(/gm) ?? []).length;
    const calls = (result.source.match(/^\s+g\d+\(/gm) ?? []).length;
    for (let i = 0; i < 5; i++) compile(structuredClone(doc)); // JIT warm-up
    const out = timeRuns(
      () => structuredClone(doc),
      (d) => compile(d),
      61,
      3,
    );
    // the instance path down to the deepest definition, and its first library node
    const path = ['n' + Math.floor((TOTAL - 202) / 3)];
    for (let k = 1; k < DEPTH; k++) path.push('k10');
    const target = { kind: 'node' as const, node: 'k0', path };
    const probe = compile(doc, { target });
    if (!probe.source)
      throw new Error(`the deep preview did not compile: ${probe.diagnostics.map((d) => d.message).join('; ')}`);
    const deep = timeRuns(
      () => structuredClone(doc),
      (d) => compile(d, { target }),
      61,
      3,
    );
    const edit = (d: GraphDocument): GraphDocument => {
      const g = d.groups[`L${DEPTH}`];
      return {
        ...d,
        groups: {
          ...d.groups,
          [g.id]: {
            ...g,
            nodes: g.nodes.map((n) => (n.id === 'k1' ? { ...n, params: { ...n.params, b: 1.7, scale: 1.7 } } : n)),
          },
        },
      };
    };
    const uniforms = timeRuns(
      () => edit(structuredClone(doc)),
      (d) => uniformValues(d, result),
      61,
      3,
    );
    const note = `median of 61, fastest`;
    return [
      {
        label: 'compile, 5 levels, 1000 nodes',
        value: out.median,
        unit: 'ms',
        note: `${note} ${out.min.toFixed(3)} ms; target < 10 ms; ${count} nodes in the document, ${expandedCount(doc)} as run, ${functions} group functions, ${calls} group calls, ${result.source.split('\n').length} lines`,
      },
      {
        label: 'preview 5 levels deep',
        value: deep.median,
        unit: 'ms',
        note: `${note} ${deep.min.toFixed(3)} ms; probe functions through every level`,
      },
      {
        label: 'inner parameter edit',
        value: uniforms.median,
        unit: 'ms',
        note: `${note} ${uniforms.min.toFixed(3)} ms; uniform values only, ${result.uniforms.length} uniforms`,
      },
    ];
  },
};
export default bench;
