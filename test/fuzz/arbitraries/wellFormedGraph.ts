/**
 * Random well-formed documents over the whole node library: every library type and
 * setting option, code nodes with generated functions, groups nested up to three deep
 * with interface ports of every type, and wires between every pair of port types the
 * conversion table allows. Wires only run from earlier to later nodes (no cycles), and
 * each wire is checked against the concrete types the compiler will infer, computed
 * here independently with the documented rules: a genType port takes the widest
 * connected genType input (int and bool count as float; float when none is connected).
 */
import fc from 'fast-check';
import { canConvert } from '../../../src/graph/conversions';
import type {
  Edge,
  GraphDocument,
  GroupDefinition,
  InterfacePort,
  NodeInstance,
  ParamValue,
  PortType,
} from '../../../src/graph/types';
import { libraryNodes } from '../../../src/nodes/library';
import { definitionPorts } from '../../../src/nodes/ports';
import type { InputSpec, NodeDefinition } from '../../../src/nodes/types';
import { Choices, drawsArb, type ChoiceDraws } from './choices';
import { generateCode, type GeneratedCode } from './codeFunction';
import { paramValue } from './paramValues';

/** Everything a builder draws: up to three group definitions, the root's nodes and its output wiring. */
export interface GraphPlan {
  readonly groups: readonly GroupPlan[];
  readonly root: readonly ChoiceDraws[];
  readonly output: ChoiceDraws;
  readonly doc: ChoiceDraws;
}

export interface GroupPlan {
  readonly header: ChoiceDraws;
  readonly nodes: readonly ChoiceDraws[];
}

/** Which user strings a builder writes (plain names, or hostile ones for injection tests). */
export interface Strings {
  label(ch: Choices): string | undefined;
  groupName(ch: Choices): string;
  interfaceName(ch: Choices, index: number): string;
  docName(ch: Choices): string | undefined;
  /** Rewrites generated code (e.g. adds comments); must keep it valid. */
  code(ch: Choices, code: string): string;
  /** A node id from a counter; must match ID_PATTERN and keep the order of `index`. */
  nodeId(index: number): string;
  /** An edge id, the same way. */
  edgeId(index: number): string;
  /** A group definition id, the same way. */
  groupId(index: number): string;
  /** Parameters no input has (ignored, with a warning); every Strings must draw the same choices. */
  extraParams(ch: Choices): Record<string, ParamValue>;
}

/** Plain, harmless strings. */
export const PLAIN_STRINGS: Strings = {
  label: (ch) => (ch.chance(0.3) ? `Node ${ch.int(100)}` : undefined),
  groupName: (ch) => `Group ${ch.int(100)}`,
  interfaceName: (_ch, i) => `port${i}`,
  docName: (ch) => (ch.chance(0.5) ? 'fuzzed graph' : undefined),
  code: (_ch, code) => code,
  nodeId: (i) => `n${String(i).padStart(3, '0')}`,
  edgeId: (i) => `e${i}`,
  groupId: (i) => `g${i}`,
  extraParams: (ch) => {
    ch.chance(0.1); // the draw hostile strings use, so both build the same graph
    return {};
  },
};

/** What a generated document exercised, for coverage checks. */
export interface Coverage {
  readonly types: Set<string>;
  readonly settings: Set<string>;
  /** "from->to" concrete port types of every wire. */
  readonly conversions: Set<string>;
  maxDepth: number;
}

/** An empty coverage record. */
export function newCoverage(): Coverage {
  return { types: new Set(), settings: new Set(), conversions: new Set(), maxDepth: 0 };
}

/** A built document plus what it should compile to. */
export interface BuiltGraph {
  readonly doc: GraphDocument;
  /** Expected ports of each code node, by scope and node id. */
  readonly code: readonly { readonly scope: string; readonly node: string; readonly expected: GeneratedCode }[];
  /** Root nodes that nothing consumes: targets for per-node compiles. */
  readonly sinks: readonly string[];
}

/** The fast-check arbitrary of graph plans. */
export function graphPlanArb(maxRootNodes = 10): fc.Arbitrary<GraphPlan> {
  const nodes = (max: number) => fc.array(drawsArb(), { maxLength: max, size: 'max' });
  return fc.record({
    groups: fc.array(fc.record({ header: drawsArb(24, 8), nodes: nodes(5) }), { maxLength: 3, size: 'max' }),
    root: fc.array(drawsArb(), { minLength: 1, maxLength: maxRootNodes, size: 'max' }),
    output: drawsArb(8, 0),
    doc: drawsArb(8, 4),
  });
}

const PORT_TYPES: readonly PortType[] = ['float', 'vec2', 'vec3', 'vec4', 'int', 'bool'];
const WIDTH: Readonly<Record<PortType, number>> = { float: 1, int: 1, bool: 1, vec2: 2, vec3: 3, vec4: 4 };
const BY_WIDTH: readonly PortType[] = ['float', 'float', 'vec2', 'vec3', 'vec4'];
const LIBRARY = libraryNodes.filter((d) => d.type !== 'output/surface');

interface Source {
  readonly node: string;
  readonly port: string;
  readonly type: PortType;
  used: boolean;
}

/** An input as the builder sees it. */
interface PlanInput {
  readonly name: string;
  readonly type: PortType | 'genType' | 'ramp' | 'float[16]' | 'vec4[16]';
  readonly connectable: boolean;
  readonly spec: InputSpec;
}

interface PlanNode {
  readonly inputs: readonly PlanInput[];
  readonly outputs: readonly { readonly name: string; readonly type: PortType | 'genType' }[];
}

interface BuiltScope {
  nodes: NodeInstance[];
  edges: Edge[];
  sources: Source[];
  code: BuiltGraph['code'][number][];
}

class Builder {
  private edgeCount = 0;
  private nodeCount = 0;
  readonly code: BuiltGraph['code'][number][] = [];

  constructor(
    private readonly strings: Strings,
    private readonly coverage: Coverage,
  ) {}

  /** Group definitions, deepest first: group k may contain instances of groups k+1 and later. */
  groups(plans: readonly GroupPlan[]): GroupDefinition[] {
    const defs: GroupDefinition[] = [];
    const depth = new Map<string, number>();
    for (let k = plans.length - 1; k >= 0; k--) {
      const ch = new Choices(plans[k].header);
      const id = this.strings.groupId(k);
      const inputs = this.interfacePorts(ch, ch.int(5), 0);
      const outputs = this.interfacePorts(ch, 1 + ch.int(3), inputs.length);
      const nested = defs.slice();
      const scope: BuiltScope = { nodes: [], edges: [], sources: [], code: [] };
      scope.nodes.push(this.node('group/input', this.strings.nodeId(this.nodeCount++)));
      for (const p of inputs) scope.sources.push({ node: scope.nodes[0].id, port: p.name, type: p.type, used: false });
      for (const draws of plans[k].nodes) this.addNode(scope, new Choices(draws), nested, `group ${id}`);
      const out = this.node('group/output', this.strings.nodeId(this.nodeCount++));
      scope.nodes.push(out);
      outputs.forEach((p) => this.wire(scope, ch, out.id, p.name, p.type, 0.85));
      const inner = scope.nodes.filter((n) => n.type === 'group').map((n) => depth.get(n.group as string) ?? 0);
      depth.set(id, 1 + Math.max(0, ...inner));
      defs.unshift({ id, name: this.strings.groupName(ch), inputs, outputs, nodes: scope.nodes, edges: scope.edges });
    }
    this.coverage.maxDepth = Math.max(this.coverage.maxDepth, ...depth.values(), 0);
    return defs;
  }

  private interfacePorts(ch: Choices, count: number, offset: number): InterfacePort[] {
    return Array.from({ length: count }, (_, i) => {
      const type = ch.pick(PORT_TYPES);
      const name = this.strings.interfaceName(ch, offset + i);
      return ch.chance(0.5) ? { name, type, default: paramValue(ch, type) } : { name, type };
    });
  }

  /** Adds one random node fed by earlier outputs of the scope. */
  addNode(scope: BuiltScope, ch: Choices, groups: readonly GroupDefinition[], where: string): void {
    const id = this.strings.nodeId(this.nodeCount++);
    // Code nodes and groups are weighted up: they are where the interesting cases are.
    const kinds = LIBRARY.length + 12 + groups.length * 6;
    const k = ch.int(kinds);
    let node: NodeInstance;
    let plan: PlanNode;
    if (k < LIBRARY.length) {
      const def = LIBRARY[k];
      const ports = definitionPorts(def);
      plan = {
        inputs: ports.inputs.map((p) => ({ name: p.name, type: p.type, connectable: p.connectable, spec: p.spec })),
        outputs: ports.outputs,
      };
      node = this.node(def.type, id, this.settings(ch, def));
    } else if (k < LIBRARY.length + 12) {
      const generated = generateCode(ch);
      plan = {
        inputs: generated.inputs.map((p) => ({
          name: p.name,
          type: p.type as PlanInput['type'],
          connectable: p.type !== 'ramp' && !p.type.endsWith('[16]'),
          spec: {},
        })),
        outputs: generated.outputs as PlanNode['outputs'],
      };
      node = { ...this.node('code', id), code: this.strings.code(ch, generated.code) };
      this.code.push({ scope: where, node: id, expected: generated });
    } else {
      const def = groups[(k - LIBRARY.length - 12) % groups.length];
      plan = {
        inputs: def.inputs.map((p) => ({ name: p.name, type: p.type, connectable: true, spec: {} })),
        outputs: def.outputs,
      };
      node = { ...this.node('group', id), group: def.id };
    }
    this.coverage.types.add(node.type);
    const genType = this.connect(scope, ch, id, plan);
    const params: Record<string, ParamValue> = {};
    const connected = new Set(scope.edges.filter((e) => e.to.node === id).map((e) => e.to.port));
    for (const input of plan.inputs) {
      if (connected.has(input.name) || !ch.chance(0.6)) continue;
      const type =
        input.type === 'genType' ? (ch.chance(0.5) ? 'float' : ch.pick(['vec2', 'vec3', 'vec4'] as const)) : input.type;
      params[input.name] = paramValue(ch, type, input.spec);
    }
    Object.assign(params, this.strings.extraParams(ch));
    scope.nodes.push({ ...node, params, ...this.cosmetics(ch) });
    for (const out of plan.outputs)
      scope.sources.push({ node: id, port: out.name, type: out.type === 'genType' ? genType : out.type, used: false });
  }

  /** Wires the node's connectable inputs; returns what genType resolves to. */
  private connect(scope: BuiltScope, ch: Choices, id: string, plan: PlanNode): PortType {
    const chosen = new Map<string, Source>();
    for (const input of plan.inputs) {
      if (!input.connectable || !ch.chance(0.7)) continue;
      const fits = scope.sources.filter((s) =>
        input.type === 'genType' ? true : canConvert(s.type, input.type as PortType),
      );
      if (!fits.length) continue;
      const fresh = fits.filter((s) => !s.used);
      chosen.set(input.name, ch.pick(fresh.length && ch.chance(0.7) ? fresh : fits));
    }
    // Dropping a wire can only narrow genType, and narrowing only helps bool sources: repeat until every wire converts.
    let genType: PortType = 'float';
    for (;;) {
      const widths = plan.inputs
        .filter((p) => p.type === 'genType' && chosen.has(p.name))
        .map((p) => WIDTH[chosen.get(p.name)!.type]);
      genType = BY_WIDTH[Math.max(0, ...widths)];
      const bad = plan.inputs.find(
        (p) =>
          chosen.has(p.name) &&
          !canConvert(chosen.get(p.name)!.type, p.type === 'genType' ? genType : (p.type as PortType)),
      );
      if (!bad) break;
      chosen.delete(bad.name);
    }
    for (const input of plan.inputs) {
      const source = chosen.get(input.name);
      if (!source) continue;
      source.used = true;
      const to = input.type === 'genType' ? genType : (input.type as PortType);
      this.coverage.conversions.add(`${source.type}->${to}`);
      scope.edges.push({
        id: this.strings.edgeId(this.edgeCount++),
        from: { node: source.node, port: source.port },
        to: { node: id, port: input.name },
      });
    }
    return genType;
  }

  /** Connects input `port` of `node` (type `type`) to a fitting source with probability `p`. */
  wire(scope: BuiltScope, ch: Choices, node: string, port: string, type: PortType, p: number): void {
    const fits = scope.sources.filter((s) => canConvert(s.type, type));
    if (!fits.length || !ch.chance(p)) return;
    const fresh = fits.filter((s) => !s.used);
    const source = ch.pick(fresh.length && ch.chance(0.8) ? fresh : fits);
    source.used = true;
    this.coverage.conversions.add(`${source.type}->${type}`);
    scope.edges.push({
      id: this.strings.edgeId(this.edgeCount++),
      from: { node: source.node, port: source.port },
      to: { node, port },
    });
  }

  private settings(ch: Choices, def: NodeDefinition): Record<string, string> | undefined {
    if (!def.settings?.length || !ch.chance(0.8)) return undefined;
    const out: Record<string, string> = {};
    for (const s of def.settings) {
      const option = ch.pick(s.options).value;
      out[s.name] = option;
      this.coverage.settings.add(`${def.type}:${s.name}=${option}`);
    }
    return out;
  }

  private cosmetics(ch: Choices): Partial<NodeInstance> {
    const label = this.strings.label(ch);
    const out: { label?: string; color?: string; preview?: NodeInstance['preview'] } = {};
    if (label !== undefined) out.label = label;
    if (ch.chance(0.2)) out.color = `#${(ch.int(0xffffff) + 1).toString(16).padStart(6, '0').slice(-6)}`;
    if (ch.chance(0.2)) out.preview = ch.pick(['slice', 'sphere', 'plot', 'off'] as const);
    return out;
  }

  node(type: string, id: string, settings?: Record<string, string>): NodeInstance {
    return {
      id,
      type,
      position: [this.nodeCount * 180, (this.nodeCount % 3) * 120],
      params: {},
      ...(settings ? { settings } : {}),
    };
  }
}

/** Builds the document a plan describes, recording coverage. */
export function buildGraph(
  plan: GraphPlan,
  strings: Strings = PLAIN_STRINGS,
  coverage: Coverage = newCoverage(),
): BuiltGraph {
  const b = new Builder(strings, coverage);
  const groups = b.groups(plan.groups);
  const root: BuiltScope = { nodes: [], edges: [], sources: [], code: [] };
  for (const draws of plan.root) b.addNode(root, new Choices(draws), groups, 'root');
  const ch = new Choices(plan.output);
  const out = b.node('output/surface', strings.nodeId(9999));
  root.nodes.push(out);
  b.wire(root, ch, out.id, 'color', 'vec4', 0.95);
  b.wire(root, ch, out.id, 'displacement', 'float', 0.3);
  coverage.types.add('output/surface');
  const docCh = new Choices(plan.doc);
  const name = strings.docName(docCh);
  const doc: GraphDocument = {
    format: 'texgraph/1',
    ...(name !== undefined ? { name } : {}),
    nodes: root.nodes,
    edges: root.edges,
    groups: Object.fromEntries(groups.map((g) => [g.id, g])),
    ...(docCh.chance(0.5)
      ? { view: { x: docCh.between(-500, 500), y: docCh.between(-500, 500), zoom: 0.1 + docCh.unit() * 4 } }
      : {}),
  };
  const consumed = new Set(root.edges.map((e) => e.from.node));
  const sinks = root.nodes.filter((n) => n.type !== 'output/surface' && !consumed.has(n.id)).map((n) => n.id);
  return { doc, code: b.code, sinks };
}
