/**
 * Group definitions as GLSL functions: one `void g<d>(in .. i<j>, out .. o<j>)` per
 * definition, emitted once however many instances call it, nested definitions first.
 * Parameters of the nodes inside are uniforms of the definition (`u_g<d>_n<k>_..`), so
 * they are shared by its instances.
 *
 * A target inside a group (per-node previews of inner nodes) is reached through probe
 * functions: `g<d>_probe(in .., out T probe)` is the definition pruned to the probed
 * value, calling the next level's probe for the instance on the target path.
 */
import type { GroupDefinition, PortType } from '../graph/types';
import { GROUP_OUTPUT_TYPE, GROUP_TYPE } from '../graph/types';
import { checkedScope, checkScope, type CheckedScope } from './checkScope';
import type { BlockRange, Compilation, GroupFunction } from './compilation';
import { emitCalls, inputExpr, localOf, type ScopeContext } from './emitScope';
import { upstream } from './prune';
import { indexedGraph } from './indexedGraph';
import { groupDefinition } from '../graph/scopeGraph';

/** A definition's emitted probe: the function and the type of the value it writes. */
export interface ProbeFunction extends GroupFunction {
  readonly type: PortType;
}

interface DefinitionPlan {
  readonly def: GroupDefinition;
  readonly d: number;
  readonly scope: CheckedScope;
  /** k of each inner node: its rank by id among all nodes of the definition (independent of pruning). */
  readonly number: ReadonlyMap<string, number>;
}

/** The group definitions of one compile. */
export class Definitions {
  private readonly plans = new Map<string, DefinitionPlan>();
  private readonly functions = new Map<string, GroupFunction | null>();
  private readonly active: string[] = [];

  /** `index`: the generated number d of each definition that can be reached. */
  constructor(
    private readonly c: Compilation,
    private readonly index: ReadonlyMap<string, number>,
  ) {}

  /** The function of definition `id`, emitting it (and what it calls) on first use. */
  function(id: string, instancePath: readonly string[]): GroupFunction | null {
    if (this.functions.has(id)) return this.functions.get(id) ?? null;
    const plan = this.enter(id, instancePath);
    if (!plan) return null;
    const result = this.emitFunction(plan);
    this.active.pop();
    this.functions.set(id, result);
    return result;
  }

  /** The probe function of definition `id` for the node at `rest` + `node` inside it. */
  probe(
    id: string,
    instancePath: readonly string[],
    rest: readonly string[],
    node: string,
    port: string | undefined,
  ): ProbeFunction | null {
    const plan = this.enter(id, instancePath);
    if (!plan) return null;
    const result = this.emitProbe(plan, rest, node, port);
    this.active.pop();
    return result;
  }

  private enter(id: string, instancePath: readonly string[]): DefinitionPlan | null {
    if (this.active.includes(id)) {
      const chain = [...this.active.slice(this.active.indexOf(id)), id].map((g) => `"${g}"`).join(' -> ');
      this.c.error({
        code: 'group-recursion',
        node: instancePath[instancePath.length - 1],
        path: instancePath.slice(0, -1),
        jsonPath: ['groups', id],
        message: `group definitions ${chain} contain themselves; a group cannot contain an instance of itself: ungroup one of them`,
      });
      return null;
    }
    const plan = this.plan(id, instancePath);
    if (plan) this.active.push(id);
    return plan;
  }

  private plan(id: string, instancePath: readonly string[]): DefinitionPlan | null {
    const hit = this.plans.get(id);
    if (hit) return hit;
    const def = groupDefinition(this.c.doc, id);
    const d = this.index.get(id);
    if (!def || d === undefined) return null; // reported by resolvePorts as missing-group
    const graph = indexedGraph(this.c.doc, { kind: 'group', id });
    const number = new Map([...graph.byId.keys()].sort().map((nodeId, k) => [nodeId, k]));
    const plan = { def, d, scope: checkedScope(graph, instancePath), number };
    this.plans.set(id, plan);
    return plan;
  }

  private context(plan: DefinitionPlan, probe?: ScopeContext['probe']): ScopeContext {
    const { scope } = plan;
    return {
      graph: scope.graph,
      typed: scope.typed,
      number: plan.number,
      prefix: `u_g${plan.d}_`,
      path: scope.path,
      group: plan.def.id,
      locals: new Map(),
      ...(probe ? { probe } : {}),
    };
  }

  private emitFunction(plan: DefinitionPlan): GroupFunction | null {
    const { def, scope } = plan;
    const outputs = scope.graph.nodes.filter((n) => n.type === GROUP_OUTPUT_TYPE).map((n) => n.id);
    if (outputs.length > 1 || (outputs.length === 0 && def.outputs.length > 0)) {
      this.c.error({
        code: outputs.length ? 'multiple-group-outputs' : 'missing-group-output',
        node: scope.path[scope.path.length - 1],
        path: scope.path.slice(0, -1),
        jsonPath: ['groups', def.id, 'nodes'],
        message: outputs.length
          ? `group "${def.name}" has ${outputs.length} group/output nodes; keep one`
          : `group "${def.name}" has outputs but no group/output node to set them; add one inside the group`,
      });
      return null;
    }
    const order = checkScope(this.c, scope, upstream(scope.graph, outputs));
    const ctx = this.context(plan);
    const body: string[] = [];
    const ranges: BlockRange[] = [];
    emitCalls(this.c, ctx, order, body, ranges);
    const out = outputs.length ? scope.typed.get(outputs[0]) : undefined;
    if (outputs.length && !out) return null;
    if (out) def.outputs.forEach((_, j) => body.push(`    o${j} = ${inputExpr(this.c, ctx, out, j)};`));
    const params = [
      ...def.inputs.map((p, j) => `in ${p.type} i${j}`),
      ...def.outputs.map((p, j) => `out ${p.type} o${j}`),
    ];
    const name = `g${plan.d}`;
    this.push(plan, `void ${name}(${params.join(', ')}) {`, body, ranges);
    return { name };
  }

  private emitProbe(
    plan: DefinitionPlan,
    rest: readonly string[],
    node: string,
    port: string | undefined,
  ): ProbeFunction | null {
    const { def, scope } = plan;
    const here = rest.length ? rest[0] : node;
    const inner = scope.graph.byId.get(here);
    if (!inner || (rest.length > 0 && inner.type !== GROUP_TYPE)) {
      this.c.error({
        code: 'unknown-target',
        node: here,
        path: scope.path,
        message: `the preview target "${here}" is not ${rest.length ? 'a group node' : 'a node'} inside group "${def.name}"; pick the target again`,
      });
      return null;
    }
    const order = checkScope(this.c, scope, upstream(scope.graph, [here]));
    const typed = scope.typed.get(here);
    if (!typed) return null;
    let value: { readonly type: PortType; readonly output: number; readonly probe?: ScopeContext['probe'] } | null;
    if (rest.length) {
      const nested = this.probe(inner.group as string, [...scope.path, here], rest.slice(1), node, port);
      value = nested && { type: nested.type, output: 0, probe: { instance: here, fn: nested.name, type: nested.type } };
    } else {
      value = targetOutput(this.c, typed.ports.outputs, typed.outputTypes, here, port, scope.path);
    }
    if (!value) return null;
    const ctx = this.context(plan, value.probe);
    const body: string[] = [];
    const ranges: BlockRange[] = [];
    emitCalls(this.c, ctx, order, body, ranges);
    body.push(`    probe = ${localOf(ctx, here, value.output)};`);
    const params = [...def.inputs.map((p, j) => `in ${p.type} i${j}`), `out ${value.type} probe`];
    const name = `g${plan.d}_probe`;
    this.push(plan, `void ${name}(${params.join(', ')}) {`, body, ranges);
    return { name, type: value.type };
  }

  private push(plan: DefinitionPlan, header: string, body: readonly string[], ranges: readonly BlockRange[]): void {
    const path = plan.scope.path;
    const lines = [header, ...body, '}'];
    this.c.blocks.push({
      lines,
      ranges: [
        { kind: 'group', path: path.slice(0, -1), node: path[path.length - 1], start: 0, end: lines.length - 1 },
        ...ranges.map((r) => ({ ...r, start: r.start + 1, end: r.end + 1 })),
      ],
    });
  }
}

/** The output a target names (the first when `port` is absent), or an 'unknown-target' error. */
export function targetOutput(
  c: Compilation,
  outputs: readonly { readonly name: string }[],
  types: readonly PortType[],
  node: string,
  port: string | undefined,
  path: readonly string[],
): { readonly type: PortType; readonly output: number } | null {
  const output = port === undefined ? 0 : outputs.findIndex((o) => o.name === port);
  if (output < 0 || output >= types.length) {
    c.error({
      code: 'unknown-target',
      node,
      path,
      port,
      message: `node "${node}" has no output ${port === undefined ? 'to preview' : `"${port}"`} (outputs: ${outputs.map((o) => o.name).join(', ') || 'none'}); pick another port`,
    });
    return null;
  }
  return { type: types[output], output };
}
