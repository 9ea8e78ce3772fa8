/**
 * The ports of any node instance: library nodes (from their shaders/ signature), code
 * nodes (from their own entry function), group instances and the group/input and
 * group/output nodes inside a group (from the group's interface).
 */
import type { GraphDocument, InterfacePort, NodeInstance, Scope } from '../graph/types';
import { CODE_TYPE, GROUP_INPUT_TYPE, GROUP_OUTPUT_TYPE, GROUP_TYPE } from '../graph/types';
import type { GroupDefinition } from '../graph/types';
import type { PortResolver } from '../graph/portResolver';
import { nodeDefinition } from '../nodes/library';
import { definitionPorts, portsOfSignature, zeroValue, type InputPort, type OutputPort } from '../nodes/ports';
import type { InputSpec, NodeDefinition } from '../nodes/types';
import type { Signature } from '../nodes/signature';
import { analyseCode } from './codeNode';
import { groupDefinition } from '../graph/scopeGraph';

/** What kind of thing a node is to the compiler. */
export type NodeKind = 'library' | 'code' | 'group' | 'group-input' | 'group-output';

/** A node's resolved ports plus what the compiler needs to call it. */
export interface ResolvedPorts {
  readonly kind: NodeKind;
  readonly inputs: readonly InputPort[];
  readonly outputs: readonly OutputPort[];
  readonly definition?: NodeDefinition;
  /** The function a library or code node calls. */
  readonly signature?: Signature;
  /** The group definition of a group instance, or the enclosing one for group/input and group/output. */
  readonly group?: GroupDefinition;
  /** Code nodes: names of the functions the code defines and the entry point's index among them. */
  readonly code?: { readonly defined: readonly string[]; readonly entry: number; readonly generic: boolean };
}

/** A problem found while resolving ports; the caller adds node, path and JSON path. */
export interface PortProblem {
  readonly code: string;
  readonly message: string;
  readonly port?: string;
  /** Line in the node's code (code nodes). */
  readonly line?: number;
  /** JSON path below the node, e.g. ['code']. */
  readonly at?: readonly (string | number)[];
}

export type PortsResult =
  | { readonly ok: true; readonly ports: ResolvedPorts }
  | { readonly ok: false; readonly problems: readonly PortProblem[] };

const CONNECTABLE: ReadonlySet<string> = new Set(['float', 'vec2', 'vec3', 'vec4', 'int', 'bool', 'genType']);
const INPUT_TYPES: ReadonlySet<string> = new Set([...CONNECTABLE, 'ramp', 'float[16]', 'vec4[16]']);
const PORT_TYPES: ReadonlySet<string> = new Set(['float', 'vec2', 'vec3', 'vec4', 'int', 'bool']);

/** Resolves the ports of `node`, which lives in `scope` of `doc`. */
export function resolvePorts(node: NodeInstance, doc: GraphDocument, scope: Scope): PortsResult {
  switch (node.type) {
    case CODE_TYPE:
      return codePorts(node);
    case GROUP_TYPE:
      return groupPorts(node, doc);
    case GROUP_INPUT_TYPE:
    case GROUP_OUTPUT_TYPE:
      return groupIoPorts(node, doc, scope);
    default:
      return libraryPorts(node);
  }
}

/** resolvePorts as the graph layer's PortResolver (parseDocument's port checks): undefined for unknown node types. */
export const portResolver: PortResolver = (node, scope, doc) => {
  const result = resolvePorts(node, doc, scope);
  if (result.ok) {
    const { inputs, outputs } = result.ports;
    return {
      inputs: inputs.map((p) => ({ name: p.name, type: p.type, connectable: p.connectable })),
      outputs: outputs.map((p) => ({ name: p.name, type: p.type })),
    };
  }
  if (result.problems.some((p) => p.code === 'unknown-node-type')) return undefined;
  return {
    error: result.problems.map((p) => (p.line !== undefined ? `line ${p.line}: ${p.message}` : p.message)).join('; '),
  };
};

// Library ports depend on the type alone; resolving is on every compile's hot path.
const libraryCache = new Map<string, PortsResult>();

function libraryPorts(node: NodeInstance): PortsResult {
  let hit = libraryCache.get(node.type);
  if (!hit) {
    hit = resolveLibraryPorts(node);
    // Unknown types are not cached: the library may grow (palette plug-ins, hot reload).
    if (hit.ok) libraryCache.set(node.type, hit);
  }
  return hit;
}

function resolveLibraryPorts(node: NodeInstance): PortsResult {
  const definition = nodeDefinition(node.type);
  if (!definition) {
    return fail({
      code: 'unknown-node-type',
      message: `unknown node type "${node.type}": it is not in the node library; replace the node or load the library that defines it`,
      at: ['type'],
    });
  }
  let ports;
  try {
    ports = definitionPorts(definition);
  } catch (e) {
    return fail({
      code: 'library-error',
      message: `the library definition of "${node.type}" is broken: ${e instanceof Error ? e.message : String(e)}`,
    });
  }
  const problems = typeProblems(ports.inputs, ports.outputs, ports.signature.params);
  return problems.length
    ? { ok: false, problems }
    : {
        ok: true,
        ports: {
          kind: 'library',
          inputs: ports.inputs,
          outputs: ports.outputs,
          definition,
          signature: ports.signature,
        },
      };
}

function codePorts(node: NodeInstance): PortsResult {
  const analysis = analyseCode(node.code ?? '');
  if (!analysis.ok) return { ok: false, problems: analysis.problems.map((p) => ({ ...p, at: ['code'] })) };
  const ports = portsOfSignature(analysis.entry, analysis.inputSpecs);
  const problems = typeProblems(ports.inputs, ports.outputs, analysis.entry.params).map((p) => ({
    ...p,
    line: analysis.entry.line,
    at: ['code'],
  }));
  if (problems.length) return { ok: false, problems };
  const entry = analysis.defined.indexOf(analysis.entry.name);
  return {
    ok: true,
    ports: {
      kind: 'code',
      inputs: ports.inputs,
      outputs: ports.outputs,
      signature: analysis.entry,
      code: { defined: analysis.defined, entry, generic: analysis.generic },
    },
  };
}

function groupPorts(node: NodeInstance, doc: GraphDocument): PortsResult {
  const group = node.group === undefined ? undefined : groupDefinition(doc, node.group);
  if (!group) {
    return fail({
      code: 'missing-group',
      message: `group node refers to group definition "${node.group ?? ''}", which the document does not define; ungroup or delete the node`,
      at: ['group'],
    });
  }
  const problems = interfaceProblems(group);
  if (problems.length) return { ok: false, problems };
  return {
    ok: true,
    ports: { kind: 'group', inputs: instanceInputs(group, doc, 0), outputs: group.outputs.map(interfaceOutput), group },
  };
}

// Definitions are immutable: their instances' inputs are worked out once per definition
// object and set of definitions (a nested definition's change changes the second).
const instanceInputsCache = new WeakMap<
  GroupDefinition,
  { readonly groups: GraphDocument['groups']; readonly inputs: readonly InputPort[] }
>();

/**
 * A group instance's inputs. Each borrows the widget metadata (range, step, widget,
 * choices, description) of the first inner input it feeds, so a promoted parameter shows
 * on the group node as it did on the inner node. Never `implicit`: an unconnected group
 * input keeps its interface default.
 */
function instanceInputs(group: GroupDefinition, doc: GraphDocument, depth: number): readonly InputPort[] {
  const hit = instanceInputsCache.get(group);
  if (hit && hit.groups === doc.groups) return hit.inputs;
  const inputs = group.inputs.map((port) => {
    const base = interfaceInput(port);
    const spec = depth < MAX_SPEC_DEPTH ? fedSpec(group, port, doc, depth) : undefined;
    return spec ? { ...base, spec } : base;
  });
  if (depth === 0) instanceInputsCache.set(group, { groups: doc.groups, inputs });
  return inputs;
}

const MAX_SPEC_DEPTH = 16;
const BORROWED: readonly (keyof InputSpec)[] = [
  'min',
  'max',
  'softMin',
  'softMax',
  'step',
  'widget',
  'options',
  'description',
];
const SCALAR_WIDGETS: ReadonlySet<string> = new Set(['slider', 'number', 'seed', 'enum', 'toggle']);

/** The spec of the first inner input that interface input `port` feeds, when its type suits the port. */
function fedSpec(
  group: GroupDefinition,
  port: InterfacePort,
  doc: GraphDocument,
  depth: number,
): InputSpec | undefined {
  const inputNodes = new Set(group.nodes.filter((n) => n.type === GROUP_INPUT_TYPE).map((n) => n.id));
  const edge = group.edges.find((e) => inputNodes.has(e.from.node) && e.from.port === port.name);
  const target = edge && group.nodes.find((n) => n.id === edge.to.node);
  if (!edge || !target) return undefined;
  let inputs: readonly InputPort[] | undefined;
  if (target.type === GROUP_TYPE) {
    const inner = target.group === undefined ? undefined : groupDefinition(doc, target.group);
    inputs = inner && inner !== group ? instanceInputs(inner, doc, depth + 1) : undefined;
  } else if (target.type !== GROUP_OUTPUT_TYPE) {
    const r = target.type === CODE_TYPE ? codePorts(target) : libraryPorts(target);
    inputs = r.ok ? r.ports.inputs : undefined;
  }
  const spec = inputs?.find((i) => i.name === edge.to.port)?.spec;
  if (!spec) return undefined;
  const out: Record<string, unknown> = {};
  for (const key of BORROWED) if (spec[key] !== undefined) out[key] = spec[key];
  // a vector port keeps the generic vector/colour widget; a scalar one may take the inner widget
  if (
    out.widget !== undefined &&
    (port.type === 'float' || port.type === 'int'
      ? !SCALAR_WIDGETS.has(out.widget as string)
      : port.type === 'bool'
        ? out.widget !== 'toggle'
        : !(out.widget === 'vector' || out.widget === 'color'))
  )
    delete out.widget;
  return Object.keys(out).length ? (out as InputSpec) : undefined;
}

function groupIoPorts(node: NodeInstance, doc: GraphDocument, scope: Scope): PortsResult {
  const group = scope.kind === 'group' ? groupDefinition(doc, scope.id) : undefined;
  if (!group) {
    return fail({
      code: 'group-io-outside-group',
      message: `a ${node.type} node only makes sense inside a group definition; delete it from the root graph`,
      at: ['type'],
    });
  }
  const problems = interfaceProblems(group);
  if (problems.length) return { ok: false, problems };
  return node.type === GROUP_INPUT_TYPE
    ? { ok: true, ports: { kind: 'group-input', inputs: [], outputs: group.inputs.map(interfaceOutput), group } }
    : { ok: true, ports: { kind: 'group-output', inputs: group.outputs.map(interfaceInput), outputs: [], group } };
}

function interfaceInput(port: InterfacePort): InputPort {
  return {
    name: port.name,
    type: port.type,
    connectable: true,
    default: port.default ?? zeroValue(port.type),
    spec: {},
  };
}

function interfaceOutput(port: InterfacePort): OutputPort {
  return { name: port.name, type: port.type };
}

function interfaceProblems(group: GroupDefinition): PortProblem[] {
  const problems: PortProblem[] = [];
  for (const port of [...group.inputs, ...group.outputs]) {
    if (!PORT_TYPES.has(port.type)) {
      problems.push({
        code: 'unknown-type',
        port: port.name,
        message: `group "${group.name}" port "${port.name}" has type "${port.type}"; use one of float, vec2, vec3, vec4, int, bool`,
      });
    }
  }
  return problems;
}

function typeProblems(
  inputs: readonly InputPort[],
  outputs: readonly OutputPort[],
  params: readonly { name: string; qualifier: string; arraySize?: number }[],
): PortProblem[] {
  const problems: PortProblem[] = [];
  for (const p of params) {
    if (p.qualifier === 'inout')
      problems.push({
        code: 'unsupported-qualifier',
        port: p.name,
        message: `parameter "${p.name}" is inout; a node's parameters must be in (an input) or out (an output): split it into an in and an out parameter`,
      });
    else if (p.qualifier === 'out' && p.arraySize !== undefined)
      problems.push({
        code: 'unknown-type',
        port: p.name,
        message: `output "${p.name}" is an array; outputs must be float, vec2, vec3, vec4, int or bool`,
      });
  }
  for (const input of inputs) {
    if (!INPUT_TYPES.has(input.type))
      problems.push({
        code: 'unknown-type',
        port: input.name,
        message: `input "${input.name}" has type "${input.type}", which a node cannot take; use float, vecN, int, bool, float[16], vec4[16] or a ramp`,
      });
  }
  for (const output of outputs) {
    if (!CONNECTABLE.has(output.type))
      problems.push({
        code: 'unknown-type',
        port: output.name,
        message: `output "${output.name}" has type "${output.type}"; outputs must be float, vec2, vec3, vec4, int or bool`,
      });
  }
  return problems;
}

function fail(problem: PortProblem): PortsResult {
  return { ok: false, problems: [problem] };
}
