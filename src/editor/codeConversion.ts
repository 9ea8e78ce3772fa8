/**
 * "Edit as code": a library node becomes a code node that computes the same thing.
 * - Settings are bound into the text: the placeholder a setting binds (a fractal sum's
 *   `basis_noise`) becomes the chosen function (`basis_simplex3`), as the compiler does
 *   for the library node, so the code calls a concrete library function.
 * - The definition's input metadata (defaults, ranges, widgets, implicit coordinates)
 *   goes into the text as `// @input` lines (nodes/inputAnnotations.ts), so sliders keep
 *   their ranges and an unconnected point still reads the texture position.
 * - Values become explicit parameters, wires stay (same id, same port names).
 * Library functions the text calls resolve by name in the compiler, as for any code node.
 */
import { interfaceRead, settingsChoice } from '../compiler/libraryFunctions';
import type { NodeInstance, ParamValue } from '../graph/types';
import { CODE_TYPE, OUTPUT_TYPE } from '../graph/types';
import { formatInputAnnotation } from '../nodes/inputAnnotations';
import { nodeDefinition } from '../nodes/library';
import { definitionPorts } from '../nodes/ports';
import { shaderSources } from '../nodes/shaderSources.generated';
import type { InputSpec } from '../nodes/types';

/** Why a node cannot become a code node, or null when it can. */
export function codeConversionProblem(node: NodeInstance): string | null {
  if (node.type === CODE_TYPE) return 'it already is a code node';
  if (node.type === OUTPUT_TYPE) return 'the graph output has to stay the output node';
  const def = nodeDefinition(node.type);
  if (!def || shaderSources[def.shader] === undefined) return `${node.type} has no library GLSL to edit`;
  const read = interfaceRead(def.shader);
  if (read !== null)
    return `${def.title} reads the shader input ${read}, which a code node may not; connect a ${def.title} node to a parameter of a code node instead`;
  return null;
}

/** The code node that replaces library node `node` (same id, position, label, colour, preview, wires), or an error message. */
export function toCodeNode(node: NodeInstance): NodeInstance | string {
  const problem = codeConversionProblem(node);
  if (problem) return `cannot edit ${node.id} as code: ${problem}`;
  const def = nodeDefinition(node.type)!;
  const choice = settingsChoice(def, node);
  if (Array.isArray(choice)) return `cannot edit ${node.id} as code: ${choice.map((p) => p.message).join('; ')}`;
  let text = shaderSources[def.shader].replace(/\s+$/, '');
  const bound = Object.keys(choice.bind);
  if (bound.length) text = text.replace(new RegExp(`\\b(?:${bound.join('|')})\\b`, 'g'), (name) => choice.bind[name]);
  const ports = definitionPorts(def);
  const notes: string[] = [];
  const values: Record<string, ParamValue> = {};
  for (const input of ports.inputs) {
    values[input.name] = input.default;
    const line = formatInputAnnotation(input.name, carried(input.spec, input.type === 'ramp'));
    if (line) notes.push(line);
  }
  const { settings: _settings, code: _code, ...rest } = node;
  void _settings;
  void _code;
  return {
    ...rest,
    type: CODE_TYPE,
    code: withAnnotations(text, notes),
    label: node.label ?? def.title,
    params: { ...values, ...node.params },
  };
}

/** The metadata an annotation carries: a ramp's default and widget are implied by its parameters (and long). */
function carried(spec: InputSpec, ramp: boolean): InputSpec {
  if (!ramp) return spec;
  const { default: _d, widget: _w, ...rest } = spec;
  void _d;
  void _w;
  return rest;
}

/** Inserts annotation lines after the text's header comment (or at the top when it has none). */
function withAnnotations(text: string, notes: readonly string[]): string {
  if (!notes.length) return text;
  const lines = text.split('\n');
  let at = 0;
  while (at < lines.length && /^\s*\/\//.test(lines[at])) at++;
  return [...lines.slice(0, at), ...notes, ...lines.slice(at)].join('\n');
}
