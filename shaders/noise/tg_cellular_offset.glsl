// tg_cellular_offset: for cellular3, the offset from p to the feature point of the cell
// o away from p's cell c (f = p - c): the cell's centre plus jitter * (h - 0.5), h in
// [0, 1)^3 from tg_pcg3d of the cell (its top 24 bits, exact in a float).
vec3 tg_cellular_offset(ivec3 c, ivec3 o, vec3 f, float jitter) {
    vec3 h = vec3(tg_pcg3d(uvec3(c + o)) >> 8u) * (1.0 / 16777216.0);
    return vec3(o) + 0.5 + jitter * (h - 0.5) - f;
}
