/**
 * The main preview's vertex stage for solids: the compiler's vertex chunk (compile with
 * stage 'vertex', vertexMain false: it defines `float tg_displacement()`) followed by a
 * main() that moves each vertex along its normal by tg_displacementScale * displacement,
 * and derives the displaced surface's normal by finite differences along a tangent frame
 * (two more evaluations), so lighting shows the relief. The chunk comes first, unchanged,
 * so driver-log line numbers match the compiler's nodeLines for that stage.
 *
 * With `mesh`, the vertices are a user's mesh in its own object space (src/mesh): the
 * texture is evaluated at tg_textureSpace * a_position (textureSpaceMatrix) and the vertex
 * drawn at tg_model * a_position (meshFrame, a uniform scale and a move), so displacement,
 * the finite differences and the camera work in the same unit-sized space as for the
 * built-in shapes.
 */

/** Declares `decl` unless the chunk already does (the compiler's interface varies with its options). */
function missing(chunk: string, pattern: RegExp, decl: string): string {
  return pattern.test(chunk) ? '' : `${decl}\n`;
}

/**
 * A vertex shader for `chunk`; uniforms: tg_viewProjection, tg_tile, tg_time,
 * tg_displacementScale, and with `mesh` also tg_model and tg_textureSpace.
 */
export function displacedVertexShader(chunk: string, options: { readonly mesh?: boolean } = {}): string {
  const mesh = options.mesh === true;
  // Object space to texture space, and object units per model unit (meshFrame scales uniformly).
  const at = (offset: string) =>
    mesh ? `(tg_textureSpace * vec4(a_position${offset}, 1.0)).xyz` : `a_position${offset}`;
  const step = (t: string) => (mesh ? ` + ${t} * (h / tg_modelScale)` : ` + ${t} * h`);
  const source = chunk.endsWith('\n') ? chunk : `${chunk}\n`;
  return `${source}${missing(source, /\bout\s+(?:highp\s+)?vec3\s+tg_position\s*;/, 'out vec3 tg_position;')}${missing(source, /\bout\s+(?:highp\s+)?vec3\s+tg_normal\s*;/, 'out vec3 tg_normal;')}${missing(source, /\bout\s+(?:highp\s+)?vec2\s+tg_uv\s*;/, 'out vec2 tg_uv;')}${missing(source, /\buniform\s+(?:highp\s+)?float\s+tg_time\s*;/, 'uniform float tg_time;')}${missing(source, /\bin\s+vec3\s+a_position\s*;/, 'in vec3 a_position;')}${missing(source, /\bin\s+vec3\s+a_normal\s*;/, 'in vec3 a_normal;')}${missing(source, /\bin\s+vec2\s+a_uv\s*;/, 'in vec2 a_uv;')}uniform mat4 tg_viewProjection;
uniform vec4 tg_tile;
uniform float tg_displacementScale;
${mesh ? 'uniform mat4 tg_model;\nuniform mat4 tg_textureSpace;\n' : ''}out vec3 tg_shadingNormal;
void main() {
  vec3 n = normalize(a_normal);
  tg_normal = n;
  tg_uv = a_uv;
${mesh ? '  float tg_modelScale = length(tg_model[0].xyz);\n' : ''}  vec3 t1 = normalize(cross(n, abs(n.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0)));
  vec3 t2 = cross(n, t1);
  const float h = 0.002;
  tg_position = ${at(step('t1'))};
  float d1 = tg_displacement() * tg_displacementScale;
  tg_position = ${at(step('t2'))};
  float d2 = tg_displacement() * tg_displacementScale;
  // tg_position ends as the undisplaced point, so the texture stays attached to the surface.
  tg_position = ${at('')};
  float d0 = tg_displacement() * tg_displacementScale;
  // cross(t1, t2) = n, so this normal points outwards like the mesh's.
  tg_shadingNormal = normalize(cross(t1 * h + n * (d1 - d0), t2 * h + n * (d2 - d0)));
  vec4 clip = tg_viewProjection * ${mesh ? '(tg_model * vec4(a_position + n * (d0 / tg_modelScale), 1.0))' : 'vec4(a_position + n * d0, 1.0)'};
  gl_Position = vec4(clip.xy * tg_tile.xy + tg_tile.zw * clip.w, clip.zw);
}
`;
}
