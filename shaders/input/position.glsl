// texture_position: the texture-space position of the shaded point (solid textures are
// functions of 3D position), and its components. Range: that of the mesh or slice.
vec3 texture_position(out float x, out float y, out float z) {
    x = tg_position.x;
    y = tg_position.y;
    z = tg_position.z;
    return tg_position;
}
