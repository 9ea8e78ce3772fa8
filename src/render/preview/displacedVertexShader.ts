/**
 * The main preview's vertex stage for solids: the compiler's vertex chunk (compile with
 * stage 'vertex', vertexMain false: it defines `float tg_displacement()`) followed by a
 * main() that moves each vertex along its normal by tg_displacementScale * displacement,
 * and derives the displaced surface's normal by finite differences along a tangent frame
 * (two more evaluations), so lighting shows the relief. The chunk comes first, unchanged,
 * so driver-log line numbers match the compiler's nodeLines for that stage.
 *
 * A user's mesh (`mesh: true`) adds two matrices: tg_model frames the object-space vertex
 * for the camera (its box centred, largest half-extent 1, like the sphere) and
 * tg_textureSpace takes it to the texture's position (the mesh's texture transform), so
 * moving the texture is a uniform change.
 */

/** Options of displacedVertexShader. */
export interface DisplacedOptions {
  /** Draw a user's mesh through tg_model and tg_textureSpace (see the file comment). */
  readonly mesh?: boolean;
}

/** Declares `decl` unless the chunk already does (the compiler's interface varies with its options). */
function missing(chunk: string, pattern: RegExp, decl: string): string {
  return pattern.test(chunk) ? '' : `${decl}\n`;
}

/** A vertex shader for `chunk`; uniforms: tg_viewProjection, tg_tile, tg_time, tg_displacementScale. */
export function displacedVertexShader(chunk: string, options: DisplacedOptions = {}): string {
  const source = chunk.endsWith('\n') ? chunk : `${chunk}\n`;
  return `${source}${missing(source, /\bout\s+(?:highp\s+)?vec3\s+tg_position\s*;/, 'out vec3 tg_position;')}${missing(source, /\bout\s+(?:highp\s+)?vec3\s+tg_normal\s*;/, 'out vec3 tg_normal;')}${missing(source, /\bout\s+(?:highp\s+)?vec2\s+tg_uv\s*;/, 'out vec2 tg_uv;')}${missing(source, /\buniform\s+(?:highp\s+)?float\s+tg_time\s*;/, 'uniform float tg_time;')}${missing(source, /\bin\s+vec3\s+a_position\s*;/, 'in vec3 a_position;')}${missing(source, /\bin\s+vec3\s+a_normal\s*;/, 'in vec3 a_normal;')}${missing(source, /\bin\s+vec2\s+a_uv\s*;/, 'in vec2 a_uv;')}${options.mesh ? MESH_MAIN : SHAPE_MAIN}`;
}

const SHAPE_MAIN = `uniform mat4 tg_viewProjection;
uniform vec4 tg_tile;
uniform float tg_displacementScale;
out vec3 tg_shadingNormal;
void main() {
  vec3 n = normalize(a_normal);
  tg_normal = n;
  tg_uv = a_uv;
  vec3 t1 = normalize(cross(n, abs(n.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0)));
  vec3 t2 = cross(n, t1);
  const float h = 0.002;
  tg_position = a_position + t1 * h;
  float d1 = tg_displacement() * tg_displacementScale;
  tg_position = a_position + t2 * h;
  float d2 = tg_displacement() * tg_displacementScale;
  // tg_position ends as the undisplaced point, so the texture stays attached to the surface.
  tg_position = a_position;
  float d0 = tg_displacement() * tg_displacementScale;
  // cross(t1, t2) = n, so this normal points outwards like the mesh's.
  tg_shadingNormal = normalize(cross(t1 * h + n * (d1 - d0), t2 * h + n * (d2 - d0)));
  vec4 clip = tg_viewProjection * vec4(a_position + n * d0, 1.0);
  gl_Position = vec4(clip.xy * tg_tile.xy + tg_tile.zw * clip.w, clip.zw);
}
`;

/** The same for a user's mesh: the tangent steps are taken in object space, h in the framed (model) space's units. */
const MESH_MAIN = `uniform mat4 tg_viewProjection;
uniform vec4 tg_tile;
uniform float tg_displacementScale;
uniform mat4 tg_model;
uniform mat4 tg_textureSpace;
out vec3 tg_shadingNormal;
void main() {
  vec3 n = normalize(a_normal);
  tg_normal = n;
  tg_uv = a_uv;
  vec3 t1 = normalize(cross(n, abs(n.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0)));
  vec3 t2 = cross(n, t1);
  const float h = 0.002;
  // tg_model scales uniformly: an object-space step of h / k is h in model space.
  float k = length(tg_model[0].xyz);
  tg_position = (tg_textureSpace * vec4(a_position + t1 * (h / k), 1.0)).xyz;
  float d1 = tg_displacement() * tg_displacementScale;
  tg_position = (tg_textureSpace * vec4(a_position + t2 * (h / k), 1.0)).xyz;
  float d2 = tg_displacement() * tg_displacementScale;
  tg_position = (tg_textureSpace * vec4(a_position, 1.0)).xyz;
  float d0 = tg_displacement() * tg_displacementScale;
  tg_shadingNormal = normalize(cross(t1 * h + n * (d1 - d0), t2 * h + n * (d2 - d0)));
  vec4 clip = tg_viewProjection * vec4((tg_model * vec4(a_position, 1.0)).xyz + n * d0, 1.0);
  gl_Position = vec4(clip.xy * tg_tile.xy + tg_tile.zw * clip.w, clip.zw);
}
`;
