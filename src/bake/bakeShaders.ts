/**
 * The programs of a bake: each triangle drawn at its UV instead of through a camera, so every
 * texel of the atlas shades the surface point it maps to. The vertex stage writes the
 * fragment interface (tg_position in texture space, tg_normal, tg_uv) plus the mesh tangent
 * (tg_tangent) that the material's tangent frame reads (compileMaterial's `tangents`). Screen
 * derivatives in this draw are derivatives across the atlas, so the material's pixel
 * footprint (tg_footprint, the bump's step) is the texel's footprint on the surface.
 */
import { compileMaterial } from '../compiler/material';
import type { CompileResult } from '../compiler/types';
import { mapChannels, type MapSpec } from '../export/maps';
import type { GraphDocument } from '../graph/types';

/**
 * The bake's vertex stage. a_uv is glTF's TEXCOORD_0 (v = 0 at the image's top): the atlas is
 * drawn with GL's v = 1 - v, so reading GL's rows bottom to top and flipping them once puts the
 * image's top row at v = 0, where glTF samples it. tg_uv is that GL-convention uv, as on the
 * built-in shapes. `tg_tile` maps the atlas's clip space onto the tile being drawn.
 */
export const BAKE_VERTEX_SHADER = `#version 300 es
precision highp float;
precision highp int;
in vec3 a_position;
in vec3 a_normal;
in vec2 a_uv;
in vec4 a_tangent;
uniform mat4 tg_textureSpace;
uniform mat3 tg_normalMatrix;
uniform vec4 tg_tile;
out vec3 tg_position;
out vec3 tg_normal;
out vec2 tg_uv;
out vec4 tg_tangent;
void main() {
  tg_position = (tg_textureSpace * vec4(a_position, 1.0)).xyz;
  tg_normal = normalize(tg_normalMatrix * a_normal);
  tg_tangent = vec4(mat3(tg_textureSpace) * a_tangent.xyz, a_tangent.w);
  tg_uv = vec2(a_uv.x, 1.0 - a_uv.y);
  gl_Position = vec4((tg_uv * 2.0 - 1.0) * tg_tile.xy + tg_tile.zw, 0.0, 1.0);
}
`;

/** The coverage pass: 1 wherever a triangle lands (the texels padding keeps). */
export const COVERAGE_FRAGMENT_SHADER = `#version 300 es
precision highp float;
out vec4 tg_fragColor;
void main() {
  tg_fragColor = vec4(1.0);
}
`;

/** The material of one map compiled for the bake (drawn with the mesh tangents); link it with BAKE_VERTEX_SHADER and mapMain(map). */
export function bakeMaterial(doc: GraphDocument, map: MapSpec): CompileResult {
  return compileMaterial(doc, { channels: mapChannels(map), tangents: true });
}
