/**
 * The final text of a stage: header (version, precision, interface, prelude), uniform
 * declarations, function blocks in emission order, and the stage's entry function. Block
 * ranges become absolute 1-based source lines here.
 *
 * The vertex stage (compile(doc, { stage: 'vertex' })) defines `float tg_displacement()`:
 * the value on the output node's displacement input, evaluated at the current vertex.
 * It reads tg_position, tg_normal and tg_uv, which the stage declares as `out` variables
 * (the fragment stage's inputs), so main() must assign them before calling it. With the
 * default `vertexMain: true` the source is a complete shader: attributes a_position,
 * a_normal, a_uv (render/Device.ts), `uniform mat4 tg_modelViewProjection`, and a main()
 * moving each vertex tg_displacement() along its normal while tg_position keeps the
 * undisplaced point (so the texture stays on the surface). With `vertexMain: false` the
 * source stops after tg_displacement(): a renderer appends its own attributes, uniforms
 * and main(). Uniform names match the fragment stage of the same graph and target (both
 * number nodes over everything feeding the output node), so the two link as one program.
 * tg_footprint(), tg_pixel_dx() and tg_pixel_dy() are 0 there: no derivatives in a vertex shader.
 */
import type { Block, BlockRange, Compilation } from './compilation';
import type { CompileStage, NodeLineRange, UniformBinding } from './types';

/** The prelude's functions of the pixel footprint (filtered noise), in every fragment program. */
export const PIXEL_DERIVATIVES: readonly string[] = [
  '// Pixel footprint of p: how much p changes across one pixel.',
  'float tg_footprint(vec3 p) { return length(fwidth(p)); }',
  'float tg_footprint(vec2 p) { return length(fwidth(p)); }',
  'float tg_footprint(float p) { return fwidth(p); }',
  "// How p changes from this pixel to the next in x and in y: the pixel footprint's axes.",
  'vec3 tg_pixel_dx(vec3 p) { return dFdx(p); }',
  'vec3 tg_pixel_dy(vec3 p) { return dFdy(p); }',
];

/** The fragment stage's version line, precisions, inputs, time and output, in every fragment program. */
export const FRAGMENT_INTERFACE: readonly string[] = [
  '#version 300 es',
  'precision highp float;',
  'precision highp int;',
  'in vec3 tg_position;',
  'in vec3 tg_normal;',
  'in vec2 tg_uv;',
  'uniform float tg_time;',
  'out vec4 tg_fragColor;',
];

/** The interface and prelude of the fragment stage (docs/architecture.md, compiler/types.ts). */
const FRAGMENT_HEADER = [...FRAGMENT_INTERFACE, ...PIXEL_DERIVATIVES];

/** The vertex stage's attributes and matrix, left out when the renderer writes its own main(). */
const VERTEX_INPUTS = [
  'in vec3 a_position;',
  'in vec3 a_normal;',
  'in vec2 a_uv;',
  'uniform mat4 tg_modelViewProjection;',
];

const VERTEX_INTERFACE = [
  // Written by main() before tg_displacement() runs; they are the fragment stage's inputs.
  'out vec3 tg_position;',
  'out vec3 tg_normal;',
  'out vec2 tg_uv;',
  'uniform float tg_time;',
  '// No derivatives in a vertex shader: displacement is evaluated unfiltered.',
  'float tg_footprint(vec3 p) { return 0.0; }',
  'float tg_footprint(vec2 p) { return 0.0; }',
  'float tg_footprint(float p) { return 0.0; }',
  'vec3 tg_pixel_dx(vec3 p) { return vec3(0.0); }',
  'vec3 tg_pixel_dy(vec3 p) { return vec3(0.0); }',
];

/** main() of the default vertex shader: displace along the normal. */
export const VERTEX_MAIN = [
  'void main() {',
  '    tg_position = a_position;',
  '    tg_normal = normalize(a_normal);',
  '    tg_uv = a_uv;',
  '    vec3 displaced = a_position + tg_normal * tg_displacement();',
  '    gl_Position = tg_modelViewProjection * vec4(displaced, 1.0);',
  '}',
];

/** The header lines of a stage. */
export function headerOf(stage: CompileStage, vertexMain: boolean): string[] {
  if (stage === 'fragment') return FRAGMENT_HEADER;
  return [
    '#version 300 es',
    'precision highp float;',
    'precision highp int;',
    ...(vertexMain ? VERTEX_INPUTS : []),
    ...VERTEX_INTERFACE,
  ];
}

/** Joins everything into the source and absolute node line ranges. `tail` holds the entry function(s). */
export function assemble(
  c: Compilation,
  header: readonly string[],
  entry: Block,
  tail: readonly string[],
): { source: string; nodeLines: NodeLineRange[] } {
  const lines: string[] = header.slice();
  for (const binding of c.uniforms) lines.push(declaration(binding));
  const nodeLines: NodeLineRange[] = [];
  const add = (block: Block) => {
    const offset = lines.length + 1; // 1-based line of the block's first line
    for (const line of block.lines) lines.push(line);
    for (const r of block.ranges) nodeLines.push(absolute(r, offset));
  };
  for (const block of c.blocks) add(block);
  add(entry);
  for (const line of tail) lines.push(line);
  return { source: lines.join('\n') + '\n', nodeLines };
}

function absolute(r: BlockRange, offset: number): NodeLineRange {
  const range = { path: r.path, node: r.node, kind: r.kind, start: r.start + offset, end: r.end + offset };
  return {
    ...range,
    ...(r.codeLine === undefined ? {} : { codeLine: r.codeLine }),
    ...(r.names === undefined ? {} : { names: r.names }),
  };
}

function declaration(binding: UniformBinding): string {
  const array = binding.type.endsWith('[16]');
  return array
    ? `uniform ${binding.type.slice(0, -4)} ${binding.name}[16];`
    : `uniform ${binding.type} ${binding.name};`;
}
