// surface: the graph output, a material. Passes the base colour through (the 2D view and
// node previews show it); the compiler reads the other inputs separately: the material
// channels for PBR shading and texture-set export (compiler/material.ts), `displacement`
// for the vertex stage of 3D previews. Defaults follow glTF's metallic-roughness model
// except metallic (0: a colour-only graph stays a dielectric, see docs/materials.md).
// Colours (base colour, emission) are sRGB-encoded values as the 2D view shows them;
// roughness, metallic, occlusion and opacity are linear in [0, 1]; `normal` is a
// tangent-space unit vector (x along u, y along v, z out of the surface); `height` is a
// relief in texture-space units, scaled by bump_strength, whose 3D gradient bends the normal.
vec4 surface(vec4 color, float roughness, float metallic, vec3 normal, float height, float bump_strength, float occlusion, vec3 emission, float opacity, float displacement) {
    return color;
}
