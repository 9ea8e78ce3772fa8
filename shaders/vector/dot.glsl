// dot_product: the dot product a . b = sum of a_i b_i (for unit vectors, the cosine
// of the angle between them). Range: [-|a||b|, |a||b|].
float dot_product(genType a, genType b) {
    return dot(a, b);
}
