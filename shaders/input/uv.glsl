// texture_uv: the surface parameterisation of the shaded point, and its components.
// Range: [0, 1] on each axis.
vec2 texture_uv(out float u, out float v) {
    u = tg_uv.x;
    v = tg_uv.y;
    return tg_uv;
}
