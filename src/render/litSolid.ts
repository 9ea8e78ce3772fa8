/**
 * How every renderer draws a solid (sphere, cube, cylinder): the main preview's look.
 * The vertex stage displaces along the normal and derives the displaced surface's normal
 * (displacedVertexShader); the fragment stage shades the texture with a headlight, nearly
 * half ambient (litFragment, tg_headlight.glsl). The browser's main preview, the headless Mesa renders (CLI,
 * goldens) and the Chromium goldens take their solid shaders and light from here.
 */
import type { UniformInput } from './Device';
import { headlight } from './headlight';
import { cameraEye, type OrbitCamera } from './OrbitCamera';
import { displacedVertexShader } from './preview/displacedVertexShader';
import { litFragment } from './preview/litFragment';

/** A vertex chunk for graphs without displacement (or views of one node): the shape as it is. */
export const NO_DISPLACEMENT =
  '#version 300 es\nprecision highp float;\nprecision highp int;\nfloat tg_displacement() { return 0.0; }\n';

/**
 * The program sources of a lit solid; `vertexChunk` is the compiler's vertex stage without
 * main (compile with stage 'vertex', vertexMain false). `mesh`: a user's mesh (tg_model and
 * tg_textureSpace uniforms; see displacedVertexShader).
 */
export function litSolidSources(
  fragmentSource: string,
  vertexChunk?: string,
  options: { readonly mesh?: boolean } = {},
): { readonly vertexSource: string; readonly fragmentSource: string } {
  return {
    vertexSource: displacedVertexShader(vertexChunk ?? NO_DISPLACEMENT, options),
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
