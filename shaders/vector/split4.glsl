// split_vec4: the components x, y, z, w of a 4-vector (r, g, b, a of a colour).
// Range: that of the components.
void split_vec4(vec4 v, out float x, out float y, out float z, out float w) {
    x = v.x;
    y = v.y;
    z = v.z;
    w = v.w;
}
