/**
 * A compiled graph's parameters, changed frame by frame without compiling: setParameter
 * updates the document through a setParam operation and recomputes only that node's
 * uniform values (compiler/uniformValues), so the program, or the caller's shader that
 * links a texgraph function, keeps running with new values.
 */
import { uniformValues } from '../compiler/uniformValues';
import { resolvePorts } from '../compiler/resolvePorts';
import type { UniformBinding } from '../compiler/types';
import { checkParamValue } from '../graph/checkParamValue';
import { applyTransaction } from '../graph/transaction';
import type { GraphDocument, NodeInstance, ParamValue, Scope } from '../graph/types';

/** Where a node lives: the root graph (default) or the inner graph of a group definition. */
export interface ParameterScope {
  /** Group definition id (GraphDocument.groups key) holding the node; absent for the root graph. */
  readonly group?: string;
}

/** What setParameter did: the uniforms whose values changed, or why nothing changed. */
export type SetParameterResult =
  | { readonly ok: true; readonly uniforms: readonly UniformBinding[] }
  | { readonly ok: false; readonly message: string };

/** The parameters of one compiled graph: its document and its uniform bindings with current values. */
export class GraphParameters {
  private current: GraphDocument;
  private readonly bindings: UniformBinding[];
  private readonly byNode = new Map<string, number[]>();

  constructor(doc: GraphDocument, bindings: readonly UniformBinding[]) {
    this.current = doc;
    this.bindings = bindings.slice();
    this.bindings.forEach((b, i) => {
      const key = nodeKey(b.group, b.node);
      const list = this.byNode.get(key);
      if (list) list.push(i);
      else this.byNode.set(key, [i]);
    });
  }

  /** The document with every parameter set so far. */
  get doc(): GraphDocument {
    return this.current;
  }

  /** Every parameter uniform with its current value. */
  get uniforms(): readonly UniformBinding[] {
    return this.bindings;
  }

  /**
   * Sets parameter `param` of node `node` (an unconnected input or a parameter-only
   * widget). The value is checked against the input's type; structural settings and
   * unknown names are refused with a message saying what to do instead.
   */
  set(node: string, param: string, value: ParamValue, where: ParameterScope = {}): SetParameterResult {
    const scope: Scope = where.group === undefined ? { kind: 'root' } : { kind: 'group', id: where.group };
    const nodes = where.group === undefined ? this.current.nodes : this.current.groups[where.group]?.nodes;
    if (!nodes)
      return fail(
        `there is no group definition "${where.group}" in the graph; use one of: ${list(Object.keys(this.current.groups))}`,
      );
    const instance = nodes.find((n) => n.id === node);
    if (!instance)
      return fail(`there is no node "${node}" in ${scopeName(where)}; node ids there: ${list(nodes.map((n) => n.id))}`);
    const problem = this.check(instance, scope, param, value);
    if (problem) return fail(problem);
    const applied = applyTransaction(this.current, {
      ops: [{ kind: 'setParam', scope, node, name: param, value }],
      origin: 'api',
    });
    if (!applied.ok) return fail(applied.error.message);
    this.current = applied.doc;
    const indexes = (this.byNode.get(nodeKey(where.group, node)) ?? []).filter((i) => this.bindings[i].param === param);
    const fresh = uniformValues(this.current, { uniforms: indexes.map((i) => this.bindings[i]) });
    indexes.forEach((i, k) => (this.bindings[i] = fresh[k]));
    return { ok: true, uniforms: fresh };
  }

  private check(instance: NodeInstance, scope: Scope, param: string, value: ParamValue): string | null {
    const resolved = resolvePorts(instance, this.current, scope);
    if (!resolved.ok)
      return `node "${instance.id}" has errors (${resolved.problems.map((p) => p.message).join('; ')}); fix the graph and load it again`;
    const input = resolved.ports.inputs.find((p) => p.name === param);
    if (!input) {
      const settings = resolved.ports.definition?.settings?.map((s) => s.name) ?? [];
      if (settings.includes(param))
        return `"${param}" of node "${instance.id}" is a structural setting (it changes the shader source): change it in the graph and load the graph again`;
      return `node "${instance.id}" (${instance.type}) has no parameter "${param}"; its parameters: ${list(resolved.ports.inputs.map((p) => p.name))}`;
    }
    const wrong = checkParamValue(value, input.type);
    return wrong ? `parameter "${param}" of node "${instance.id}" is ${input.type}: ${wrong}` : null;
  }
}

function nodeKey(group: string | undefined, node: string): string {
  return `${group ?? ''}\u0000${node}`;
}

function scopeName(where: ParameterScope): string {
  return where.group === undefined ? 'the root graph' : `group definition "${where.group}"`;
}

function list(names: readonly string[]): string {
  return names.length ? names.map((n) => `"${n}"`).join(', ') : '(none)';
}

function fail(message: string): SetParameterResult {
  return { ok: false, message };
}
