/**
 * The body of main() or of a group function: one call per node in evaluation order,
 * each into generated locals (`n<k>_<output>`), inputs read from upstream locals (through
 * the conversion table) or from generated uniforms.
 */
import { convertExpr } from '../graph/conversions';
import type { PortType } from '../graph/types';
import { analyseCode } from './codeNode';
import { settingsChoice, type SettingsChoice } from './libraryFunctions';
import type { BlockRange, Compilation } from './compilation';
import type { IndexedGraph } from './indexedGraph';
import type { TypedNode } from './typecheck';
import { rampUniforms, uniformValue } from './uniformValue';
import type { Signature } from '../nodes/signature';
import type { InputSpec } from '../nodes/types';
import type { UniformBinding, UniformType } from './types';

/** A graph being emitted, with its generated names. */
export interface ScopeContext {
  readonly graph: IndexedGraph;
  readonly typed: ReadonlyMap<string, TypedNode>;
  /** The generated index k of each node (n<k>). */
  readonly number: ReadonlyMap<string, number>;
  /** 'u_' for the root graph, 'u_g<d>_' inside group definition d. */
  readonly prefix: string;
  /** Group instance path of this graph ([] for the root). */
  readonly path: readonly string[];
  /** The group definition id when inside one. */
  readonly group?: string;
  /** One group instance called through a probe function instead of its definition's function. */
  readonly probe?: { readonly instance: string; readonly fn: string; readonly type: PortType };
  /** Output local names by node, filled as they are first needed. */
  readonly locals: Map<string, readonly string[]>;
}

const INDENT = '    ';
const RAMP_PARTS = ['colors', 'positions', 'count', 'mode'] as const;
type RampPart = (typeof RAMP_PARTS)[number];

/** The local holding output `output` of node `id`. */
export function localOf(ctx: ScopeContext, id: string, output: number): string {
  let names = ctx.locals.get(id);
  if (!names) {
    names = localNames(ctx, id);
    ctx.locals.set(id, names);
  }
  return names[output];
}

function localNames(ctx: ScopeContext, id: string): string[] {
  const typed = ctx.typed.get(id) as TypedNode;
  const k = ctx.number.get(id) as number;
  const outputs = typed.ports.outputs;
  switch (typed.ports.kind) {
    case 'group-input':
      return outputs.map((_, j) => `i${j}`);
    case 'library':
      // Library output names come from the library's GLSL; anything else is a user string.
      return outputs.map((o) => `n${k}_${o.name}`);
    default:
      return ctx.probe?.instance === id ? [`n${k}_probe`] : outputs.map((_, j) => `n${k}_o${j}`);
  }
}

/** The shader inputs an unconnected input can read (InputSpec.implicit). */
const IMPLICIT: Readonly<
  Record<NonNullable<InputSpec['implicit']>, { readonly expr: string; readonly type: PortType }>
> = {
  position: { expr: 'tg_position', type: 'vec3' },
  uv: { expr: 'tg_uv', type: 'vec2' },
  normal: { expr: 'tg_normal', type: 'vec3' },
};

/**
 * The GLSL expression of input `index` of a typed node: the converted upstream local, the
 * converted shader input an unconnected `implicit` input reads, or the input's uniform
 * (also for an implicit input of a type the shader input does not convert to).
 */
export function inputExpr(c: Compilation, ctx: ScopeContext, typed: TypedNode, index: number): string {
  const input = typed.inputs[index];
  const source = input.source;
  if (source) {
    const expr = localOf(ctx, source.node, source.output);
    return source.type === input.type ? expr : (convertExpr(expr, source.type, input.type as PortType) as string);
  }
  const implicit = input.port.spec.implicit;
  if (implicit !== undefined) {
    const from = IMPLICIT[implicit];
    const expr = from && convertExpr(from.expr, from.type, input.type as PortType);
    if (expr) return expr;
  }
  return uniformOf(c, ctx, typed, index, null);
}

/** The prefix of a node's uniform names: `u_n<k>_` (root) or `u_g<d>_n<k>_` (in group definition d). */
function uniformPrefix(ctx: ScopeContext, typed: TypedNode): string {
  return `${ctx.prefix}n${ctx.number.get(typed.id) as number}_`;
}

/** A uniform's name below its node's prefix. Library parameter names come from the library's GLSL; anything else is a user string. */
function uniformSuffix(typed: TypedNode, index: number): string {
  return typed.ports.kind === 'library' ? typed.inputs[index].port.name : `i${index}`;
}

const RAMP_TYPES: Readonly<Record<RampPart, UniformType>> = {
  colors: 'vec4[16]',
  positions: 'float[16]',
  count: 'int',
  mode: 'int',
};

/** Declares (once) and names the uniform of an unconnected input; `part` selects a ramp's colors/positions/count/mode. */
function uniformOf(c: Compilation, ctx: ScopeContext, typed: TypedNode, index: number, part: RampPart | null): string {
  // Declared once per typed node and slot: a group's probe function reuses its definition's
  // typed nodes, and so its uniforms. Keyed by object, not by the (freshly built) name.
  let slots = c.uniformSlots.get(typed);
  if (!slots)
    c.uniformSlots.set(
      typed,
      (slots = { prefix: uniformPrefix(ctx, typed), names: new Array<string | undefined>(typed.inputs.length) }),
    );
  // Plain inputs by index; ramp parts after them, four per input.
  const slot = part === null ? index : typed.inputs.length + index * 4 + RAMP_PARTS.indexOf(part);
  const known = slots.names[slot];
  if (known !== undefined) return known;
  const input = typed.inputs[index];
  const base = slots.prefix + uniformSuffix(typed, index);
  const name = part === null ? base : `${base}_${part}`;
  const raw = typed.node.params[input.port.name] ?? input.port.default;
  const type = part === null ? (input.type as UniformType) : RAMP_TYPES[part];
  const value = part === null ? uniformValue(type, raw, input.port.spec) : rampUniforms(raw)[part];
  const binding: UniformBinding =
    ctx.group === undefined
      ? { name, type, path: ctx.path, node: typed.id, param: input.port.name, value }
      : { name, type, path: ctx.path, node: typed.id, param: input.port.name, group: ctx.group, value };
  c.uniforms.push(binding);
  slots.names[slot] = name;
  return name;
}

/** How each parameter of a signature is passed: an input, a ramp part, or an output local. */
type ArgPlan =
  | { readonly kind: 'in'; readonly input: number }
  | { readonly kind: 'ramp'; readonly input: number; readonly part: RampPart }
  | { readonly kind: 'out'; readonly output: number };

const argPlans = new WeakMap<Signature, readonly ArgPlan[]>();

/** The argument plan of a signature (its ports are derived from it, so the plan is per signature). */
function argPlan(signature: Signature, typed: TypedNode): readonly ArgPlan[] {
  let plan = argPlans.get(signature);
  if (plan) return plan;
  const inputIndex = new Map(typed.inputs.map((input, i) => [input.port.name, i]));
  const outputIndex = new Map(typed.ports.outputs.map((output, i) => [output.name, i]));
  plan = signature.params.map((param): ArgPlan => {
    if (param.qualifier !== 'in') return { kind: 'out', output: outputIndex.get(param.name) as number };
    const input = inputIndex.get(param.name);
    if (input !== undefined) return { kind: 'in', input };
    const part = RAMP_PARTS.find((p) => param.name.endsWith(`_${p}`)) as RampPart;
    return { kind: 'ramp', input: inputIndex.get(param.name.slice(0, -part.length - 1)) as number, part };
  });
  argPlans.set(signature, plan);
  return plan;
}

/** Appends the calls of `ids` (in order) to `lines`, with a 'call' range per node. */
export function emitCalls(
  c: Compilation,
  ctx: ScopeContext,
  ids: readonly string[],
  lines: string[],
  ranges: BlockRange[],
): void {
  for (const id of ids) {
    const typed = ctx.typed.get(id);
    if (!typed || typed.ports.kind === 'group-input' || typed.ports.kind === 'group-output') continue;
    const start = lines.length;
    const ok = typed.ports.kind === 'group' ? groupCall(c, ctx, typed, lines) : functionCall(c, ctx, typed, lines);
    if (ok && lines.length > start)
      ranges.push({ kind: 'call', path: ctx.path, node: id, start, end: lines.length - 1 });
  }
}

function functionCall(c: Compilation, ctx: ScopeContext, typed: TypedNode, lines: string[]): boolean {
  const { ports, node } = typed;
  const signature = ports.signature;
  if (!signature) return false;
  const user = { path: ctx.path, node: node.id };
  let fn: string;
  if (ports.kind === 'library' && ports.definition) {
    const choice = settingsChoice(ports.definition, node);
    if (Array.isArray(choice)) {
      const at = [...ctx.graph.jsonBase, 'nodes', ctx.graph.nodeIndex(node.id), 'settings'];
      for (const p of choice)
        c.error({
          code: 'unknown-setting',
          node: node.id,
          path: ctx.path,
          jsonPath: [...at, p.setting],
          message: p.message,
        });
      return false;
    }
    fn = c.library(ports.definition.shader, choice as SettingsChoice, typed.genType, user);
  } else {
    const code = node.code ?? '';
    if (!namesAllowed(c, ctx, node.id, code)) return false;
    // genType only in the body (no genType port) stands for float, as for a node with none connected.
    fn = c.code(code, ports.code?.generic ? (typed.genType ?? 'float') : null, user);
  }
  // One string built by concatenation: the final join flattens it once (args.join would copy every argument an extra time).
  let call = `${fn}(`;
  const plan = argPlan(signature, typed);
  for (let a = 0; a < plan.length; a++) {
    const arg = plan[a];
    if (a > 0) call += ', ';
    if (arg.kind === 'in') call += inputExpr(c, ctx, typed, arg.input);
    else if (arg.kind === 'ramp') call += uniformOf(c, ctx, typed, arg.input, arg.part);
    else {
      const local = localOf(ctx, node.id, arg.output);
      lines.push(`${INDENT}${typed.outputTypes[arg.output]} ${local};`);
      call += local;
    }
  }
  call += ')';
  if (signature.returnType === 'void') lines.push(`${INDENT}${call};`);
  else lines.push(`${INDENT}${typed.outputTypes[0]} ${localOf(ctx, node.id, 0)} = ${call};`);
  return true;
}

/** Reports the names a code node may not use (codeNames.ts) at their lines; false when there are any. */
function namesAllowed(c: Compilation, ctx: ScopeContext, id: string, code: string): boolean {
  const analysis = analyseCode(code);
  const problems = analysis.ok ? analysis.nameProblems : [];
  if (!problems.length) return true;
  const jsonPath = [...ctx.graph.jsonBase, 'nodes', ctx.graph.nodeIndex(id), 'code'];
  // The line goes into the message too, as for GLSL errors mapped to code (mapGlslLog.ts).
  for (const p of problems)
    c.error({
      code: p.code,
      node: id,
      path: ctx.path,
      line: p.line,
      jsonPath,
      message: `line ${p.line} of the node's code: ${p.message}`,
    });
  return false;
}

function groupCall(c: Compilation, ctx: ScopeContext, typed: TypedNode, lines: string[]): boolean {
  const { node } = typed;
  const probe = ctx.probe?.instance === node.id ? ctx.probe : undefined;
  const fn = probe ? { name: probe.fn } : c.groupFunction(node.group as string, [...ctx.path, node.id]);
  if (!fn) return false;
  const args = typed.inputs.map((_, i) => inputExpr(c, ctx, typed, i));
  if (probe) {
    lines.push(`${INDENT}${probe.type} ${localOf(ctx, node.id, 0)};`);
    args.push(localOf(ctx, node.id, 0));
  } else {
    typed.outputTypes.forEach((type, o) => {
      lines.push(`${INDENT}${type} ${localOf(ctx, node.id, o)};`);
      args.push(localOf(ctx, node.id, o));
    });
  }
  lines.push(`${INDENT}${fn.name}(${args.join(', ')});`);
  return true;
}
