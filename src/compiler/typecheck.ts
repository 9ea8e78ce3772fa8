/**
 * Type checking: the concrete type of every port of every node to compile. genType ports
 * take the widest connected genType input (float < vec2 < vec3 < vec4; int and bool count
 * as float; float when none is connected). Every edge whose types differ gets a conversion
 * from the one table (graph/conversions.ts); an edge no conversion covers is an error.
 */
import { canConvert, conversionKind } from '../graph/conversions';
import type { Diagnostic } from '../graph/diagnostic';
import type { Edge, NodeInstance, PortType } from '../graph/types';
import type { InputPort } from '../nodes/ports';
import type { ResolvedPorts } from './resolvePorts';
import { edgeOnPort, type IndexedGraph } from './indexedGraph';

/** The concrete type an input receives. */
export type InputType = PortType | 'ramp' | 'float[16]' | 'vec4[16]';

/** Where a connected input's value comes from. */
export interface InputSource {
  readonly node: string;
  /** Index of the output among the source node's outputs. */
  readonly output: number;
  readonly type: PortType;
}

export interface TypedInput {
  readonly port: InputPort;
  readonly type: InputType;
  readonly source?: InputSource;
}

/** A node with every port's concrete type. */
export interface TypedNode {
  readonly id: string;
  readonly node: NodeInstance;
  readonly ports: ResolvedPorts;
  /** What genType stands for in this instance; null when the node has no genType port. */
  readonly genType: PortType | null;
  readonly inputs: readonly TypedInput[];
  readonly outputTypes: readonly PortType[];
}

/** What is known about the nodes of one graph so far: typed ones and ones that cannot be typed. */
export interface TypeState {
  readonly typed: Map<string, TypedNode>;
  readonly failed: Set<string>;
}

const WIDTH: Readonly<Record<string, number>> = { float: 1, int: 1, bool: 1, vec2: 2, vec3: 3, vec4: 4 };
const BY_WIDTH: readonly PortType[] = ['float', 'float', 'vec2', 'vec3', 'vec4'];

/** The width a type wired into a genType input counts as (1 for scalars and unknowns). */
export function genTypeWidth(type: string): number {
  return WIDTH[type] ?? 1;
}

/** What genType stands for given the widest width wired into a node's genType inputs (0: none, float). */
export function genTypeOfWidth(widest: number): PortType {
  return BY_WIDTH[widest];
}

/**
 * Types the nodes of `order` (topological) into `state`; `path` is the group instance path
 * diagnostics name. A node whose ports cannot be resolved, or that is fed by such a node,
 * ends in `failed`; only the first cause is reported, and nodes already known are skipped.
 */
export function typecheck(
  graph: IndexedGraph,
  order: readonly string[],
  path: readonly string[],
  state: TypeState,
  diagnostics: Diagnostic[],
): void {
  const { typed, failed } = state;
  const where = { path };
  for (const id of order) {
    if (typed.has(id) || failed.has(id)) continue;
    const node = graph.byId.get(id) as NodeInstance;
    const ports = graph.ports(id);
    if (!ports) {
      const nodeAt = [...graph.jsonBase, 'nodes', graph.nodeIndex(id)];
      for (const p of graph.portProblems(id)) {
        diagnostics.push({
          severity: 'error',
          code: p.code,
          message: p.message,
          node: id,
          path: where.path,
          ...(p.port !== undefined ? { port: p.port } : {}),
          ...(p.line !== undefined ? { line: p.line } : {}),
          jsonPath: [...nodeAt, ...(p.at ?? [])],
        });
      }
      failed.add(id);
      continue;
    }
    const result = typeNode(graph, node, ports, typed, failed, where, diagnostics);
    if (result) typed.set(id, result);
    else failed.add(id);
  }
}

function typeNode(
  graph: IndexedGraph,
  node: NodeInstance,
  ports: ResolvedPorts,
  typed: ReadonlyMap<string, TypedNode>,
  failed: ReadonlySet<string>,
  where: { readonly path: readonly string[] },
  diagnostics: Diagnostic[],
): TypedNode | null {
  const declared = ports.inputs;
  const sources: (InputSource | undefined)[] = new Array<InputSource | undefined>(declared.length);
  let ok = true;
  let widest = 0;
  const incoming = graph.incoming.get(node.id);
  if (incoming) {
    for (let e = 0; e < incoming.length; e++) {
      const edge = incoming[e];
      const portName = edge.to.port;
      const index = indexOfName(declared, portName);
      const input = index < 0 ? undefined : declared[index];
      if (!input || !input.connectable) {
        edgeError(
          graph,
          edge,
          'to',
          where,
          diagnostics,
          input ? 'not-connectable' : 'missing-port',
          node.id,
          portName,
          input
            ? `input "${portName}" of node "${node.id}" is a parameter (${input.type}) and cannot take a wire; delete edge "${edge.id}" and set the value on the node`
            : `edge "${edge.id}" ends at input "${portName}" of node "${node.id}", which has no such input (inputs: ${names(declared)}); reconnect or delete the edge`,
        );
        ok = false;
        continue;
      }
      const from = edge.from.node;
      if (failed.has(from)) {
        ok = false;
        continue;
      }
      const source = typed.get(from);
      if (!source) continue; // a dangling edge, reported by indexedGraph
      const output = indexOfName(source.ports.outputs, edge.from.port);
      if (output < 0) {
        edgeError(
          graph,
          edge,
          'from',
          where,
          diagnostics,
          'missing-port',
          from,
          edge.from.port,
          `edge "${edge.id}" starts at output "${edge.from.port}" of node "${from}", which has no such output (outputs: ${names(source.ports.outputs)}); reconnect or delete the edge`,
        );
        ok = false;
        continue;
      }
      const type = source.outputTypes[output];
      sources[index] = { node: from, output, type };
      if (input.type === 'genType') widest = Math.max(widest, genTypeWidth(type));
    }
  }
  const genType: PortType | null = isGeneric(ports) ? genTypeOfWidth(widest) : null;
  const inputs: TypedInput[] = new Array<TypedInput>(declared.length);
  for (let i = 0; i < declared.length; i++) {
    const port = declared[i];
    const type = (port.type === 'genType' ? genType : port.type) as InputType;
    const source = sources[i];
    inputs[i] = source ? { port, type, source } : { port, type };
    if (source && source.type !== type && !canConvert(source.type, type as PortType)) {
      const edge = edgeOnPort(incoming ?? [], port.name) as Edge;
      edgeError(
        graph,
        edge,
        null,
        where,
        diagnostics,
        'impossible-conversion',
        node.id,
        port.name,
        `cannot feed ${source.type} output "${edge.from.port}" of node "${source.node}" into ${type} input "${port.name}" of node "${node.id}": there is no conversion between ${source.type} and ${type}${hint(source.type, type as PortType)}`,
      );
      ok = false;
    }
  }
  if (!ok) return null;
  let outputTypes: PortType[] | readonly PortType[];
  if (genType === null) outputTypes = ports.outputs.map((p) => p.type as PortType);
  else outputTypes = ports.outputs.map((p) => (p.type === 'genType' ? genType : p.type));
  return { id: node.id, node, ports, genType, inputs, outputTypes };
}

function indexOfName(ports: readonly { readonly name: string }[], name: string): number {
  for (let i = 0; i < ports.length; i++) if (ports[i].name === name) return i;
  return -1;
}

const generic = new WeakMap<ResolvedPorts['inputs'], boolean>();

/** Whether a node has genType ports (cached per input list: a library type's lists are shared, others are fresh per node). */
function isGeneric(ports: ResolvedPorts): boolean {
  let hit = generic.get(ports.inputs);
  if (hit === undefined) {
    hit = ports.inputs.some((p) => p.type === 'genType') || ports.outputs.some((p) => p.type === 'genType');
    generic.set(ports.inputs, hit);
  }
  return hit;
}

function edgeError(
  graph: IndexedGraph,
  edge: Edge,
  end: 'from' | 'to' | null,
  where: { readonly path: readonly string[] },
  diagnostics: Diagnostic[],
  code: string,
  node: string,
  port: string,
  message: string,
): void {
  const jsonPath = [...graph.jsonBase, 'edges', graph.edgeIndex(edge), ...(end ? [end] : [])];
  diagnostics.push({ severity: 'error', code, message, node, path: where.path, port, jsonPath });
}

function names(ports: readonly { name: string }[]): string {
  return ports.length ? ports.map((p) => p.name).join(', ') : 'none';
}

function hint(from: PortType, to: PortType): string {
  if (conversionKind(from, 'float') !== null && conversionKind('float', to) !== null)
    return `; insert a node that turns the ${from} into a float first`;
  return '; use a node that produces the needed type';
}
