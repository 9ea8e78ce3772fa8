// combine_vec4: the 4-vector (x, y, z, w) (a colour (r, g, b, a)). Range: that of the inputs.
vec4 combine_vec4(float x, float y, float z, float w) {
    return vec4(x, y, z, w);
}
