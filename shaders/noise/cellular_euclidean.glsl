// cellular_euclidean: the Euclidean length of an offset, as cellular3's distance
// setting binds it (sqrt(dot(d, d)): the same bits as cellular3 had before the setting).
float cellular_euclidean(vec3 d) {
    return sqrt(dot(d, d));
}
