/**
 * Uniform values for a new document of the same structure, without compiling: the editor
 * calls this on every slider move and uploads the values to the program it already has.
 */
import type { GraphDocument, NodeInstance, Scope } from '../graph/types';
import { resolvePorts, type ResolvedPorts } from './resolvePorts';
import type { CompileResult, UniformBinding } from './types';
import { rampUniforms, uniformValue, type UniformData } from './uniformValue';
import { groupDefinition } from '../graph/scopeGraph';

/**
 * The bindings of `result` with values read from `doc`. A binding whose node or parameter
 * no longer exists keeps its old value (the structure changed: compile again).
 */
export function uniformValues(doc: GraphDocument, result: Pick<CompileResult, 'uniforms'>): UniformBinding[] {
  const nodes = new Map<string, Map<string, NodeInstance>>();
  const ports = new Map<NodeInstance, ResolvedPorts | null>();
  const nodeOf = (group: string | undefined, id: string): NodeInstance | undefined => {
    const key = group ?? '';
    let index = nodes.get(key);
    if (!index) {
      const list = group === undefined ? doc.nodes : (groupDefinition(doc, group)?.nodes ?? []);
      index = new Map(list.map((n) => [n.id, n]));
      nodes.set(key, index);
    }
    return index.get(id);
  };
  const portsOf = (node: NodeInstance, scope: Scope): ResolvedPorts | null => {
    if (!ports.has(node)) {
      const r = resolvePorts(node, doc, scope);
      ports.set(node, r.ok ? r.ports : null);
    }
    return ports.get(node) ?? null;
  };
  return result.uniforms.map((binding) => {
    const node = nodeOf(binding.group, binding.node);
    if (!node) return binding;
    const scope: Scope = binding.group === undefined ? { kind: 'root' } : { kind: 'group', id: binding.group };
    const input = portsOf(node, scope)?.inputs.find((p) => p.name === binding.param);
    if (!input) return binding;
    const raw = node.params[binding.param] ?? input.default;
    const value: UniformData =
      input.type === 'ramp' ? rampPart(binding.name, raw) : uniformValue(binding.type, raw, input.spec);
    return { ...binding, value };
  });
}

function rampPart(name: string, raw: Parameters<typeof rampUniforms>[0]): UniformData {
  const ramp = rampUniforms(raw);
  if (name.endsWith('_colors')) return ramp.colors;
  if (name.endsWith('_positions')) return ramp.positions;
  if (name.endsWith('_count')) return ramp.count;
  return ramp.mode;
}
