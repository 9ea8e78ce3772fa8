/**
 * How every renderer draws a solid (sphere, cube, cylinder): the main preview's look.
 * The vertex stage displaces along the normal and derives the displaced surface's normal
 * (displacedVertexShader); the fragment stage shades the texture with a headlight, nearly
 * half ambient (litFragment). The browser's main preview, the headless Mesa renders (CLI,
 * goldens) and the Chromium goldens take their solid shaders and light from here.
 */
import type { UniformInput } from './Device';
import { cameraEye, type OrbitCamera } from './OrbitCamera';
import { displacedVertexShader } from './preview/displacedVertexShader';
import { litFragment } from './preview/litFragment';

/** A vertex chunk for graphs without displacement (or views of one node): the shape as it is. */
export const NO_DISPLACEMENT =
  '#version 300 es\nprecision highp float;\nprecision highp int;\nfloat tg_displacement() { return 0.0; }\n';

/** The program sources of a lit solid; `vertexChunk` is the compiler's vertex stage without main (compile with stage 'vertex', vertexMain false). */
export function litSolidSources(
  fragmentSource: string,
  vertexChunk?: string,
): { readonly vertexSource: string; readonly fragmentSource: string } {
  return {
    vertexSource: displacedVertexShader(vertexChunk ?? NO_DISPLACEMENT),
    fragmentSource: litFragment(fragmentSource, { shadingNormal: true }),
  };
}

/** The lighting and displacement uniforms of a lit solid seen by `camera`. */
export function litSolidUniforms(camera: OrbitCamera, displacementScale = 1): Record<string, UniformInput> {
  return {
    tg_lighting: { type: 'float', value: 1 },
    tg_lightDirection: { type: 'vec3', value: headlight(camera) },
    tg_displacementScale: { type: 'float', value: displacementScale },
    // The eye, for view-dependent (PBR) shading of material programs (materialShading.ts).
    tg_eye: { type: 'vec3', value: cameraEye(camera) },
  };
}

/** A light above and to the left of the camera (object space), so the lit side faces the viewer. */
export function headlight(camera: OrbitCamera): [number, number, number] {
  const eye = cameraEye(camera);
  const d = Math.hypot(eye[0], eye[1], eye[2]) || 1;
  const f = [eye[0] / d, eye[1] / d, eye[2] / d];
  // right = normalize(cross(up, f)) with up = +y; then up' = cross(f, right).
  const rl = Math.hypot(f[2], f[0]) || 1;
  const r = [f[2] / rl, 0, -f[0] / rl];
  const u = [f[1] * r[2] - f[2] * r[1], f[2] * r[0] - f[0] * r[2], f[0] * r[1] - f[1] * r[0]];
  const l = [f[0] - 0.45 * r[0] + 0.6 * u[0], f[1] - 0.45 * r[1] + 0.6 * u[1], f[2] - 0.45 * r[2] + 0.6 * u[2]];
  const n = Math.hypot(l[0], l[1], l[2]);
  return [l[0] / n, l[1] / n, l[2] / n];
}
