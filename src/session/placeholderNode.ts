/**
 * Placeholders: nodes whose type no library defines (a file from a newer version, a
 * plug-in that is not loaded). They are kept exactly as read so saving writes them back;
 * the editor shows them with the ports their wires name (types from the other ends) and
 * their stored values read-only, and the compiler refuses whatever depends on them.
 */
import type { Edge, GraphDocument, NodeInstance, ParamValue, Scope } from '../graph/types';
import { CODE_TYPE, GROUP_INPUT_TYPE, GROUP_OUTPUT_TYPE, GROUP_TYPE } from '../graph/types';
import { scopeGraph } from '../graph/scopeGraph';
import { resolvePorts } from '../compiler/resolvePorts';
import { nodeDefinition } from '../nodes/library';
import type { DeclaredType, InputPort, OutputPort } from '../nodes/ports';

/** A placeholder's header colour (unless the node has its own): grey, the colour of no category. */
export const PLACEHOLDER_COLOR = '#5c5c63';
/** Heights (world units) of the placeholder box: the two lines naming the type, and one row per stored value. */
export const PLACEHOLDER_HEAD_H = 30;
export const PLACEHOLDER_ROW_H = 13;

/** The placeholder box's height for `rows` stored values. */
export function placeholderBoxHeight(rows: number): number {
  return PLACEHOLDER_HEAD_H + rows * PLACEHOLDER_ROW_H + 6;
}

const BUILT_IN = new Set<string>([CODE_TYPE, GROUP_TYPE, GROUP_INPUT_TYPE, GROUP_OUTPUT_TYPE]);

/** Whether a node's type is unknown to the library (and not one of the built-in kinds). */
export function isPlaceholderNode(node: NodeInstance): boolean {
  return !BUILT_IN.has(node.type) && nodeDefinition(node.type) === undefined;
}

/** The ports a node's wires name: an input per wire ending at it, an output per port wires leave from, in wire order. */
export function portsFromWires(
  doc: GraphDocument,
  node: NodeInstance,
  scope: Scope,
): { inputs: InputPort[]; outputs: OutputPort[] } {
  const graph = scopeGraph(doc, scope);
  const edges: readonly Edge[] = graph?.edges ?? [];
  const nodes = graph?.nodes ?? [];
  const inputs: InputPort[] = [];
  const outputs: OutputPort[] = [];
  for (const e of edges) {
    if (e.to.node === node.id && !inputs.some((p) => p.name === e.to.port)) {
      const type = otherEndType(doc, scope, nodes, e.from.node, e.from.port, 'out');
      inputs.push({ name: e.to.port, type, connectable: true, default: 0, spec: {} });
    }
    if (e.from.node === node.id && !outputs.some((p) => p.name === e.from.port)) {
      outputs.push({ name: e.from.port, type: otherEndType(doc, scope, nodes, e.to.node, e.to.port, 'in') });
    }
  }
  return { inputs, outputs };
}

/** The type of the port at a wire's other end; float when it cannot be known (another placeholder, a per-instance genType). */
function otherEndType(
  doc: GraphDocument,
  scope: Scope,
  nodes: readonly NodeInstance[],
  id: string,
  port: string,
  side: 'in' | 'out',
): DeclaredType {
  const other = nodes.find((n) => n.id === id);
  if (!other || isPlaceholderNode(other)) return 'float';
  const r = resolvePorts(other, doc, scope);
  if (!r.ok) return 'float';
  const type = (side === 'out' ? r.ports.outputs : r.ports.inputs).find((p) => p.name === port)?.type;
  return type === 'float' || type === 'vec2' || type === 'vec3' || type === 'vec4' || type === 'int' || type === 'bool'
    ? type
    : 'float';
}

/** A placeholder's stored values as read-only rows: name and the value as short text. */
export function placeholderRows(node: NodeInstance): { readonly name: string; readonly value: string }[] {
  const rows = Object.entries(node.params).map(([name, value]) => ({ name, value: valueText(value) }));
  for (const [name, value] of Object.entries(node.settings ?? {})) rows.push({ name, value: JSON.stringify(value) });
  return rows;
}

function valueText(value: ParamValue): string {
  if (typeof value === 'number') return String(Math.round(value * 1000) / 1000);
  if (isNumbers(value)) return `(${value.map((v) => Math.round(v * 1000) / 1000).join(', ')})`;
  if (typeof value === 'object') return `ramp, ${value.stops.length} stops`;
  return typeof value === 'string' ? JSON.stringify(value) : String(value);
}

function isNumbers(value: ParamValue): value is readonly number[] {
  return Array.isArray(value);
}
