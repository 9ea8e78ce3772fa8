// cellular_chebyshev: the Chebyshev length of an offset, max(|x|, |y|, |z|), as
// cellular3's distance setting binds it: square, box-shaped cells.
float cellular_chebyshev(vec3 d) {
    vec3 a = abs(d);
    return max(a.x, max(a.y, a.z));
}
