// cosine: cos(x), x in radians, component-wise. Range: [-1, 1].
genType cosine(genType x) {
    return cos(x);
}
