// unit_vector: v / |v|, the direction of v with length 1; the zero vector gives zero
// (GLSL normalize leaves it undefined). Range: length 1, or 0.
genType unit_vector(genType v) {
    float len = length(v);
    return len > 0.0 ? v / len : v;
}
