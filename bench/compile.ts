// Compile time of generated graphs of 10 to 5,000 nodes: a mix of library nodes (maths,
// noise, fractal sums with settings) and instances of three group definitions (one nested
// in another). Every node is upstream of the output, so every one is compiled.
// Targets: 1,000 nodes under 5 ms; the 1,000-node time at most 12x the 100-node one.
import { compile } from '../src/compiler/compile';
import type { Edge, GraphDocument, GroupDefinition, NodeInstance } from '../src/graph/types';
import { nodeDefinition } from '../src/nodes/library';
import { definitionPorts } from '../src/nodes/ports';
import { timeRuns, type Bench, type Figure } from './bench';

const LIBRARY = [
  'math/add',
  'math/multiply',
  'math/sin',
  'noise/perlin3',
  'noise/simplex3',
  'fractal/fbm',
  'fractal/turbulence',
  'color/mix',
];
const SIZES = [10, 100, 1000, 5000];

interface Kind {
  readonly type: string;
  readonly group?: string;
  readonly inputs: readonly string[];
  readonly output: string;
}

/** A small deterministic PRNG (mulberry32): the same graphs on every run. */
function random(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

function libraryKinds(): Kind[] {
  const kinds: Kind[] = [];
  for (const type of LIBRARY) {
    const def = nodeDefinition(type);
    if (!def) continue; // the library may not have it (yet)
    const ports = definitionPorts(def);
    const inputs = ports.inputs
      .filter((p) => p.connectable && ['float', 'vec2', 'vec3', 'vec4', 'genType'].includes(p.type))
      .map((p) => p.name);
    const output = ports.outputs.find((p) => ['float', 'vec2', 'vec3', 'vec4', 'genType'].includes(p.type));
    if (inputs.length && output) kinds.push({ type, inputs, output: output.name });
  }
  return kinds;
}

function at(id: string, type: string, extra: Partial<NodeInstance> = {}): NodeInstance {
  return { id, type, position: [0, 0], params: {}, ...extra };
}

function wire(from: string, fromPort: string, to: string, toPort: string, id: string): Edge {
  return { id, from: { node: from, port: fromPort }, to: { node: to, port: toPort } };
}

/** A definition: x -> chain of `length` library nodes -> y, optionally around an instance of `inner`. */
function definition(id: string, kinds: readonly Kind[], length: number, inner?: string): GroupDefinition {
  const nodes: NodeInstance[] = [at('in', 'group/input'), at('out', 'group/output')];
  const edges: Edge[] = [];
  let prev = { node: 'in', port: 'x' };
  if (inner) {
    nodes.push(at('inner', 'group', { group: inner }));
    edges.push(wire('in', 'x', 'inner', 'x', 'e-inner'));
    prev = { node: 'inner', port: 'y' };
  }
  for (let i = 0; i < length; i++) {
    const kind = kinds[i % kinds.length];
    nodes.push(at(`k${i}`, kind.type));
    edges.push(wire(prev.node, prev.port, `k${i}`, kind.inputs[0], `e${i}`));
    prev = { node: `k${i}`, port: kind.output };
  }
  edges.push(wire(prev.node, prev.port, 'out', 'y', 'e-out'));
  return { id, name: id, inputs: [{ name: 'x', type: 'vec3' }], outputs: [{ name: 'y', type: 'float' }], nodes, edges };
}

/** A graph of `size` nodes (plus the output): 90% library nodes, 10% group instances; node i feeds node i+1 and random later ones. */
export function generatedGraph(size: number, seed = 1): GraphDocument {
  const rand = random(seed);
  const kinds = libraryKinds();
  const groups = {
    A: definition('A', kinds, 4),
    B: definition('B', kinds, 3, 'A'),
    C: definition('C', kinds.slice(1), 5),
  };
  const groupKinds: Kind[] = Object.keys(groups).map((g) => ({ type: 'group', group: g, inputs: ['x'], output: 'y' }));
  const nodes: NodeInstance[] = [];
  const nodeKinds: Kind[] = [];
  const edges: Edge[] = [];
  for (let i = 0; i < size; i++) {
    const kind =
      rand() < 0.1 ? groupKinds[Math.floor(rand() * groupKinds.length)] : kinds[Math.floor(rand() * kinds.length)];
    const id = `n${i}`;
    nodes.push(
      at(
        id,
        kind.type,
        kind.group
          ? { group: kind.group }
          : kind.type === 'fractal/fbm' && rand() < 0.5
            ? { settings: { basis: 'simplex3' } }
            : {},
      ),
    );
    nodeKinds.push(kind);
    if (i === 0) continue;
    kind.inputs.forEach((input, j) => {
      if (j > 0 && rand() < 0.4) return; // left as a parameter
      const from = j === 0 ? i - 1 : Math.floor(rand() * i);
      edges.push(wire(`n${from}`, nodeKinds[from].output, id, input, `e${edges.length}`));
    });
  }
  nodes.push(at('output', 'output/surface'));
  edges.push(wire(`n${size - 1}`, nodeKinds[size - 1].output, 'output', 'color', 'e-color'));
  return { format: 'texgraph/1', nodes, edges, groups };
}

const bench: Bench = {
  name: 'compile',
  run(): Figure[] {
    const docs = new Map(SIZES.map((size) => [size, generatedGraph(size)]));
    // Warm the JIT on every size first, so the first size measured is not the slowest.
    for (const doc of docs.values()) for (let i = 0; i < 3; i++) compile(structuredClone(doc));
    const figures: Figure[] = [];
    const times = new Map<number, number>();
    for (const [size, doc] of docs) {
      const result = compile(doc);
      if (!result.source)
        throw new Error(
          `the generated ${size}-node graph did not compile: ${result.diagnostics.map((d) => d.message).join('; ')}`,
        );
      const runs = size >= 5000 ? 21 : size >= 1000 ? 61 : 101;
      const { median, min } = timeRuns(
        () => structuredClone(doc),
        (d) => compile(d),
        runs,
        3,
      );
      times.set(size, median);
      figures.push({
        label: `compile ${size} nodes`,
        value: median,
        unit: 'ms',
        note: `median of ${runs}, fastest ${min.toFixed(3)} ms; ${result.source.split('\n').length} lines, ${result.uniforms.length} uniforms`,
      });
    }
    const ratio = (times.get(1000) as number) / (times.get(100) as number);
    figures.push({ label: '1000 / 100 nodes', value: ratio, unit: 'x', note: 'target <= 12 (linear would be 10)' });
    return figures;
  },
};
export default bench;
