// surface_normal: the unit surface normal at the shaded point. Range: each component in [-1, 1].
vec3 surface_normal() {
    return tg_normal;
}
