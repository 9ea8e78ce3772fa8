// cellular_manhattan: the Manhattan (taxicab) length of an offset, |x| + |y| + |z|,
// as cellular3's distance setting binds it: diamond-shaped cells.
float cellular_manhattan(vec3 d) {
    vec3 a = abs(d);
    return a.x + a.y + a.z;
}
