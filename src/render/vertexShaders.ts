/**
 * The vertex stages paired with every compiled fragment shader. They write the
 * fragment interface (tg_position, tg_normal, tg_uv; see compiler/types.ts):
 *   slice  - the 2D slice: a quad over the viewport, tg_position = the slice rectangle
 *            at depth tg_sliceDepth, so image x/y are texture x/y;
 *   shape  - a solid (sphere, cube, cylinder) seen by the orbit camera, tg_position = the
 *            object-space vertex position, optionally displaced along the normal;
 *   sample - one point per value to read (sampling at exact positions).
 * `tg_tile` maps the full image's clip space onto the tile being drawn
 * (xy scale, zw offset), so big images render in tiles with identical results.
 */

const ATTRIBUTES = `in vec3 a_position;
in vec3 a_normal;
in vec2 a_uv;
`;

const HEADER = `#version 300 es
precision highp float;
precision highp int;
${ATTRIBUTES}out vec3 tg_position;
out vec3 tg_normal;
out vec2 tg_uv;
`;

/**
 * The 2D slice: image [0,1]^2 -> texture-space rectangle tg_sliceRect (origin xy, size zw)
 * at z = tg_sliceDepth. With `fixedDepth` the depth is a literal instead: the GLSL
 * linker then propagates the constant z into the fragment stage and folds it through
 * the noise (about a quarter faster on llvmpipe for 3D noise), at the price of one
 * program per depth. Batch renders use it; interactive slicing keeps the uniform.
 */
export function sliceVertexShader(fixedDepth?: number): string {
  const depth = fixedDepth === undefined ? 'tg_sliceDepth' : glslFloat(fixedDepth);
  return `${HEADER}uniform vec4 tg_tile;
uniform vec4 tg_sliceRect;
${fixedDepth === undefined ? 'uniform float tg_sliceDepth;\n' : ''}void main() {
  tg_uv = a_uv;
  tg_normal = vec3(0.0, 0.0, 1.0);
  tg_position = vec3(tg_sliceRect.xy + a_uv * tg_sliceRect.zw, ${depth});
  gl_Position = vec4((a_uv * 2.0 - 1.0) * tg_tile.xy + tg_tile.zw, 0.0, 1.0);
}
`;
}

/** A float as a GLSL literal that reads back as the same 32-bit value. */
function glslFloat(v: number): string {
  if (!Number.isFinite(v)) throw new RangeError(`slice depth must be finite, got ${v}`);
  const f = Math.fround(v);
  const text = String(f);
  return /[.e]/.test(text) ? text : `${text}.0`;
}

/**
 * A solid seen through tg_viewProjection. `displacement`, when given, defines
 * `float tg_displacement()`: either the compiler's vertex stage without main()
 * (compile(doc, { stage: 'vertex', vertexMain: false }): it starts with #version and
 * declares the tg_* outputs and tg_time itself), or a bare chunk of GLSL. The vertex moves
 * that far along its normal while tg_position keeps the undisplaced point, so the texture
 * stays attached to the surface.
 */
export function shapeVertexShader(displacement?: string): string {
  const main = `uniform mat4 tg_viewProjection;
uniform vec4 tg_tile;
void main() {
  tg_position = a_position;
  tg_normal = normalize(a_normal);
  tg_uv = a_uv;
  vec3 p = a_position${displacement ? ' + tg_normal * tg_displacement()' : ''};
  vec4 clip = tg_viewProjection * vec4(p, 1.0);
  gl_Position = vec4(clip.xy * tg_tile.xy + tg_tile.zw * clip.w, clip.zw);
}
`;
  return withDisplacement(main, displacement);
}

/** Points: vertex i lands on pixel (i mod width, i / width) of a tg_sampleSize target; tg_position = the point. */
export function sampleVertexShader(): string {
  return `${HEADER}uniform vec2 tg_sampleSize;
void main() {
  int width = int(tg_sampleSize.x);
  tg_position = a_position;
  tg_normal = a_normal;
  tg_uv = a_uv;
  ivec2 pixel = ivec2(gl_VertexID % width, gl_VertexID / width);
  gl_Position = vec4((vec2(pixel) + 0.5) / tg_sampleSize * 2.0 - 1.0, 0.0, 1.0);
  gl_PointSize = 1.0;
}
`;
}

/**
 * A user's mesh (src/mesh) seen through tg_viewProjection, like shapeVertexShader, but
 * tg_position is the texture-space point tg_textureSpace * a_position (textureSpaceMatrix)
 * and the vertex is drawn at tg_model * a_position (meshFrame: the bounding box to the
 * built-in shapes' unit size). `displacement` as in shapeVertexShader; pass it only for a
 * mesh dense enough to displace (render/meshDisplacement.ts). The displacement is in the
 * framed space's units, as on the built-in shapes.
 */
export function meshVertexShader(displacement?: string): string {
  const main = `uniform mat4 tg_viewProjection;
uniform vec4 tg_tile;
uniform mat4 tg_model;
uniform mat4 tg_textureSpace;
void main() {
  tg_position = (tg_textureSpace * vec4(a_position, 1.0)).xyz;
  tg_normal = normalize(a_normal);
  tg_uv = a_uv;
  vec3 p = (tg_model * vec4(a_position, 1.0)).xyz${displacement ? ' + tg_normal * tg_displacement()' : ''};
  vec4 clip = tg_viewProjection * vec4(p, 1.0);
  gl_Position = vec4(clip.xy * tg_tile.xy + tg_tile.zw * clip.w, clip.zw);
}
`;
  return withDisplacement(main, displacement);
}

/** `main` after the header, or after the displacement chunk (the compiler's vertex stage or bare GLSL). */
function withDisplacement(main: string, displacement?: string): string {
  if (!displacement) return HEADER + main;
  if (/^\s*#version/.test(displacement)) return `${displacement.trimEnd()}\n${ATTRIBUTES}${main}`;
  const time = /uniform\s+(highp\s+)?float\s+tg_time\s*;/.test(displacement) ? '' : 'uniform float tg_time;\n';
  return `${HEADER}${time}${displacement.trimEnd()}\n${main}`;
}
