/**
 * The main() that shows a material program (compileMaterial: tg_material(), no main): the
 * glTF metallic-roughness shading of shaders/shading/ (headlight plus the GLSL studio
 * environment), or one channel alone, picked by the uniform tg_materialView so switching
 * views links nothing. Appended after the compiled source, so driver-log lines still
 * match the compiler's nodeLines. Shading is in linear light: base colour and emission
 * are decoded from sRGB, the result encoded back for the sRGB framebuffer and PNGs.
 */
import { librarySource } from '../compiler/librarySource';
import type { UniformInput } from './Device';
import { headlight, PLANE_CAMERA } from './headlight';

/** What a material view shows: the shaded material or one channel; the index is tg_materialView. */
export const MATERIAL_VIEWS = [
  'shaded',
  'baseColor',
  'roughness',
  'metallic',
  'normal',
  'height',
  'occlusion',
  'emission',
] as const;
export type MaterialView = (typeof MATERIAL_VIEWS)[number];

let shading: string | null = null;

/** The shading functions and main(); append to a material program's source. */
export function materialShadingMain(): string {
  shading ??= librarySource(['shading/tg_pbr_shade', 'shading/tg_srgb_decode', 'shading/tg_srgb_encode']);
  return `${shading}uniform int tg_materialView;
uniform vec3 tg_lightDirection;
uniform vec3 tg_eye;
uniform float tg_orthographic;
void main() {
    TgMaterial m = tg_material();
    vec3 p = tg_shadedPosition();
    // The plane (2D view) is seen straight on; solids from the orbit camera's eye.
    vec3 v = tg_orthographic > 0.5 ? vec3(0.0, 0.0, 1.0) : normalize(tg_eye - p);
    vec3 n = m.normal;
    if (dot(n, v) < 0.0 && dot(normalize(tg_normal), v) < 0.0) n = -n; // a back face seen through an opening
    vec3 c;
    switch (tg_materialView) {
        case 1: c = m.baseColor.rgb; break;
        case 2: c = vec3(m.roughness); break;
        case 3: c = vec3(m.metallic); break;
        case 4: c = m.tangentNormal * 0.5 + 0.5; break;
        case 5: c = vec3(m.height); break;
        case 6: c = vec3(m.occlusion); break;
        case 7: c = m.emission; break;
        default:
            c = tg_srgb_encode(tg_pbr_shade(tg_srgb_decode(m.baseColor.rgb), m.roughness, m.metallic, m.occlusion, tg_srgb_decode(m.emission), n, v, normalize(tg_lightDirection)));
    }
    tg_fragColor = vec4(c, tg_materialView == 0 || tg_materialView == 1 ? m.baseColor.a * m.opacity : 1.0);
}
`;
}

/** The plane's light: the headlight of a camera that sees it straight on. */
const PLANE_LIGHT = headlight(PLANE_CAMERA);

/**
 * Uniforms of materialShadingMain: the view, and for the plane its fixed light and eye.
 * Solids take tg_lightDirection and tg_eye from litSolidUniforms (viewUniforms sets them).
 */
export function materialViewUniforms(view: MaterialView, solid: boolean): Record<string, UniformInput> {
  const uniforms: Record<string, UniformInput> = {
    tg_materialView: { type: 'int', value: MATERIAL_VIEWS.indexOf(view) },
    tg_orthographic: { type: 'float', value: solid ? 0 : 1 },
  };
  if (!solid) {
    uniforms.tg_lightDirection = { type: 'vec3', value: PLANE_LIGHT };
    uniforms.tg_eye = { type: 'vec3', value: [0, 0, 1] };
  }
  return uniforms;
}
