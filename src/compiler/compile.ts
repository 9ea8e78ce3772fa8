/**
 * compile(): graph -> one GLSL ES 3.00 shader (docs/architecture.md, "The compiler contract").
 *
 * Stages: resolve ports (resolvePorts.ts, lazily per node through indexedGraph.ts) -> prune
 * to what the target depends on (prune.ts) -> order topologically, ties by id (order.ts)
 * -> typecheck in that order (typecheck.ts; genType flows downstream, so typing needs the
 * order) -> emit (emitScope.ts, groupFunction.ts, assemble.ts). Pruning comes before
 * typing so a broken node elsewhere does not stop a per-node preview from compiling.
 *
 * Output target: the output/surface node's `color` input. The value on that wire is
 * written to tg_fragColor with the preview rule (float -> grey with alpha 1, see toVec4)
 * rather than the wire's splat, so the output looks like the preview of the node feeding it.
 *
 * Names: root node k is its rank by id among the nodes the target needs (for target
 * 'output': everything feeding the output node, colour and displacement alike, so the
 * fragment and vertex stages of one graph agree on uniform names). Group definition d is
 * its rank by id among the definitions reachable from those nodes.
 */
import { convertExpr } from '../graph/conversions';
import type { GraphDocument, NodeInstance, PortType } from '../graph/types';
import { GROUP_TYPE, OUTPUT_TYPE } from '../graph/types';
import { assemble, headerOf, VERTEX_MAIN } from './assemble';
import { checkedScope, checkScope, type CheckedScope } from './checkScope';
import { Compilation, type BlockRange } from './compilation';
import { emitCalls, inputExpr, localOf, type ScopeContext } from './emitScope';
import { Definitions, targetOutput } from './groupFunction';
import { upstream } from './prune';
import { edgeOnPort, indexedGraph, type IndexedGraph } from './indexedGraph';
import type { CompileOptions, CompileResult, CompileTarget } from './types';
import { deepestGroup, MAX_GROUP_DEPTH } from '../graph/groupDepth';
import { groupDefinition } from '../graph/scopeGraph';

/**
 * Compiles `doc` for `options.target` (default: the graph output) into one shader stage.
 * Never throws: a failure inside texgraph is reported as one (code 'internal-error'), not
 * as a problem of the graph or its GLSL, and the caller keeps its last good picture.
 */
export function compile(doc: GraphDocument, options: CompileOptions = {}): CompileResult {
  try {
    return compileUnguarded(doc, options);
  } catch (e) {
    const what = e instanceof Error ? `${e.name}: ${e.message}` : String(e);
    const message = `texgraph failed while compiling this graph (an internal error, not a mistake in the graph or its GLSL: ${what.slice(0, 300)}); the last good picture is kept; please report it with the graph`;
    return {
      source: '',
      uniforms: [],
      nodeLines: [],
      diagnostics: [{ severity: 'error', code: 'internal-error', message }],
    };
  }
}

function compileUnguarded(doc: GraphDocument, options: CompileOptions): CompileResult {
  const stage = options.stage ?? 'fragment';
  const c = new Compilation(doc, stage);
  // Group functions are built recursively: a document that skipped parseDocument could nest 100,000 deep.
  if (tooDeep(c, doc)) return failed(c);
  const root = indexedGraph(doc, { kind: 'root' });
  const plan = planRoot(c, root, options.target ?? { kind: 'output' });
  if (!plan) return failed(c);
  const sorted = [...plan.numbered].sort();
  const number = new Map<string, number>();
  for (let k = 0; k < sorted.length; k++) number.set(sorted[k], k);
  const definitions = new Definitions(c, definitionIndex(doc, root, plan.numbered));
  c.groupFunction = (group, instancePath) => definitions.function(group, instancePath);
  const scope = checkedScope(root, []);
  const order = checkScope(c, scope, plan.numbered, { ids: sorted, rank: number });
  const probe = plan.probe ? probeOf(c, definitions, root, plan.probe) : undefined;
  if (probe === null) return failed(c);
  const ctx: ScopeContext = {
    graph: root,
    typed: scope.typed,
    number,
    prefix: 'u_',
    path: [],
    locals: new Map(),
    ...(probe ? { probe } : {}),
  };
  // The entry function's lines from its header on, so call ranges are relative to it as they are emitted.
  const entry: string[] = [stage === 'fragment' ? 'void main() {' : 'float tg_displacement() {'];
  const ranges: BlockRange[] = [];
  emitCalls(c, ctx, order.filter(plan.emits), entry, ranges);
  const value = plan.value(ctx, scope);
  if (!value || c.diagnostics.some((d) => d.severity === 'error')) return failed(c);
  const vertexMain = options.vertexMain ?? true;
  entry.push(
    stage === 'fragment'
      ? `    tg_fragColor = ${toVec4(value.expr, value.type)};`
      : `    return ${convertExpr(value.expr, value.type, 'float') ?? '0.0'};`,
    '}',
  );
  const tail = stage === 'vertex' && vertexMain ? VERTEX_MAIN : [];
  const { source, nodeLines } = assemble(c, headerOf(stage, vertexMain), { lines: entry, ranges }, tail);
  return { source, uniforms: c.uniforms, nodeLines, diagnostics: c.diagnostics, outputType: value.type };
}

/** Reports (and says whether) groups nest deeper than the compiler follows. */
export function tooDeep(c: Compilation, doc: GraphDocument): boolean {
  const deepest = deepestGroup(doc);
  if (!deepest || deepest.depth <= MAX_GROUP_DEPTH) return false;
  c.error({
    code: 'group-too-deep',
    path: [],
    jsonPath: ['groups', deepest.id],
    message: `group "${deepest.id}" nests groups ${deepest.depth} levels deep, more than the ${MAX_GROUP_DEPTH} texgraph supports: ungroup some of the inner groups`,
  });
  return true;
}

/** What the root graph must compute for a target. */
interface RootPlan {
  /** Nodes named (numbered) and type-checked: the target's dependencies and the target node. */
  readonly numbered: ReadonlySet<string>;
  /** Whether this stage emits the call of a node. */
  readonly emits: (id: string) => boolean;
  /** A target inside a group: the root instance on its path and the rest of the way. */
  readonly probe?: {
    readonly instance: string;
    readonly rest: readonly string[];
    readonly node: string;
    readonly port?: string;
  };
  /** The value the stage writes, once the calls are emitted. */
  value(ctx: ScopeContext, scope: CheckedScope): { readonly expr: string; readonly type: PortType } | null;
}

function planRoot(c: Compilation, root: IndexedGraph, target: CompileTarget): RootPlan | null {
  if (target.kind === 'output') return planOutput(c, root);
  const path = target.path ?? [];
  const id = path.length ? path[0] : target.node;
  const node = root.byId.get(id);
  if (!node || (path.length > 0 && node.type !== GROUP_TYPE)) {
    c.error({
      code: 'unknown-target',
      node: id,
      path: [],
      message: `the preview target "${id}" is not ${path.length ? 'a group node' : 'a node'} of the graph; pick the target again`,
    });
    return null;
  }
  const set = upstream(root, [id]);
  if (path.length) {
    return {
      numbered: set,
      emits: all,
      probe: {
        instance: id,
        rest: path.slice(1),
        node: target.node,
        ...(target.port !== undefined ? { port: target.port } : {}),
      },
      value: (ctx) => ({ expr: localOf(ctx, id, 0), type: (ctx.probe as { type: PortType }).type }),
    };
  }
  return {
    numbered: set,
    emits: all,
    value: (ctx, scope) => {
      const typed = scope.typed.get(id);
      const out = typed && targetOutput(c, typed.ports.outputs, typed.outputTypes, id, target.port, []);
      return out ? { expr: localOf(ctx, id, out.output), type: out.type } : null;
    },
  };
}

const all = () => true;

/** The root graph's one Output node; reports a missing or second one. */
export function outputNode(c: Compilation, root: IndexedGraph): NodeInstance | null {
  const outputs = root.nodes.filter((n) => n.type === OUTPUT_TYPE && root.byId.get(n.id) === n);
  if (outputs.length !== 1) {
    c.error({
      code: outputs.length ? 'multiple-outputs' : 'missing-output',
      node: outputs[1]?.id,
      path: [],
      jsonPath: ['nodes'],
      message: outputs.length
        ? `the graph has ${outputs.length} Output nodes (${outputs.map((n) => `"${n.id}"`).join(', ')}); keep one`
        : 'the graph has no Output node; add one (output/surface) and connect the texture to its color input',
    });
    return null;
  }
  return outputs[0];
}

function planOutput(c: Compilation, root: IndexedGraph): RootPlan | null {
  const output = outputNode(c, root);
  if (!output) return null;
  const port = c.stage === 'fragment' ? 'color' : 'displacement';
  const incoming = root.incoming.get(output.id);
  const edge = incoming && edgeOnPort(incoming, port);
  const numbered = upstream(root, [output.id]);
  let emits: (id: string) => boolean;
  if (!edge) emits = () => false;
  else if (incoming?.length === 1)
    emits = (id) => id !== output.id; // the stage's input is all that feeds the output
  else {
    const needed = upstream(root, [edge.from.node]);
    emits = (id) => needed.has(id);
  }
  return {
    numbered,
    emits,
    value: (ctx, scope) => {
      const typed = scope.typed.get(output.id);
      if (!typed) return null;
      const index = typed.inputs.findIndex((input) => input.port.name === port);
      const source = typed.inputs[index].source;
      if (c.stage === 'fragment' && source)
        return { expr: localOf(ctx, source.node, source.output), type: source.type };
      return { expr: inputExpr(c, ctx, typed, index), type: c.stage === 'fragment' ? 'vec4' : 'float' };
    },
  };
}

function probeOf(
  c: Compilation,
  definitions: Definitions,
  root: IndexedGraph,
  probe: NonNullable<RootPlan['probe']>,
): ScopeContext['probe'] | null {
  const instance = root.byId.get(probe.instance) as NodeInstance;
  if (!root.ports(instance.id)) return null; // missing group: already reported by checkScope
  const fn = definitions.probe(instance.group as string, [instance.id], probe.rest, probe.node, probe.port);
  return fn ? { instance: instance.id, fn: fn.name, type: fn.type } : null;
}

/** Rank by id of every group definition reachable from the numbered root nodes. */
export function definitionIndex(
  doc: GraphDocument,
  root: IndexedGraph,
  numbered: ReadonlySet<string>,
): Map<string, number> {
  const found = new Set<string>();
  const visit = (nodes: Iterable<NodeInstance>) => {
    for (const node of nodes) {
      const id = node.group;
      // Own properties only: a group named "constructor" must not find Object's.
      const def = id === undefined ? undefined : groupDefinition(doc, id);
      if (node.type !== GROUP_TYPE || id === undefined || found.has(id) || !def) continue;
      found.add(id);
      visit(def.nodes);
    }
  };
  visit([...numbered].map((id) => root.byId.get(id) as NodeInstance));
  return new Map([...found].sort().map((id, d) => [id, d]));
}

/** A value of any port type as the colour a preview shows: scalars grey, alpha 1 unless given. */
export function toVec4(expr: string, type: PortType): string {
  switch (type) {
    case 'vec4':
      return expr;
    case 'vec3':
      return `vec4(${expr}, 1.0)`;
    case 'vec2':
      return `vec4(${expr}, 0.0, 1.0)`;
    case 'float':
      return `vec4(vec3(${expr}), 1.0)`;
    case 'int':
      return `vec4(vec3(float(${expr})), 1.0)`;
    default:
      return `vec4(vec3(${expr} ? 1.0 : 0.0), 1.0)`;
  }
}

export function failed(c: Compilation): CompileResult {
  return { source: '', uniforms: [], nodeLines: [], diagnostics: c.diagnostics };
}
