// split_vec3: the components x, y, z of a 3-vector. Range: that of the components.
void split_vec3(vec3 v, out float x, out float y, out float z) {
    x = v.x;
    y = v.y;
    z = v.z;
}
