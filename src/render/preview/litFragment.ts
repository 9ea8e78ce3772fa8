/**
 * Simple lighting for solids, wrapped around a compiled fragment shader without touching
 * its lines: `main` is renamed in place and a new `main` appended that calls it and shades
 * the colour. Line numbers in driver logs therefore still match the compiler's nodeLines.
 * tg_lighting = 0 turns the shading off (value reads) in the same program.
 */

import { librarySource } from '../../compiler/librarySource';

const MAIN = /\bvoid\s+main\s*\(\s*(?:void\s*)?\)/;

/** Options of litFragment. */
export interface LitOptions {
  /** Shade with `in vec3 tg_shadingNormal` (the displaced surface's normal, from the vertex stage) instead of tg_normal. */
  readonly shadingNormal?: boolean;
}

let headlightSource: string | null = null;

/** The fragment shader lit by the headlight from tg_lightDirection (object space; tg_headlight.glsl). */
export function litFragment(source: string, options: LitOptions = {}): string {
  if (!MAIN.test(source)) return source;
  const normal = options.shadingNormal ? 'tg_shadingNormal' : 'tg_normal';
  headlightSource ??= librarySource(['shading/tg_headlight']);
  return `${source.replace(MAIN, 'void tg_unlitMain()')}
${headlightSource}${options.shadingNormal ? 'in vec3 tg_shadingNormal;\n' : ''}uniform float tg_lighting;
uniform vec3 tg_lightDirection;
void main() {
  tg_unlitMain();
  if (tg_lighting > 0.5) tg_fragColor.rgb = tg_headlight(tg_fragColor.rgb, normalize(${normal}), normalize(tg_lightDirection));
}
`;
}
