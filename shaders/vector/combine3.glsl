// combine_vec3: the 3-vector (x, y, z). Range: that of the inputs.
vec3 combine_vec3(float x, float y, float z) {
    return vec3(x, y, z);
}
