// logarithm: the natural logarithm ln(x), component-wise; x <= 0 gives 0 instead of
// -inf/NaN (Blender's safe log). Range: any.
genType logarithm(genType x) {
    genType positive = 1.0 - step(x, genType(0.0));
    // Where x <= 0 log sees |x| + 1 >= 1, finite, and the product is 0; elsewhere x itself.
    return positive * log(abs(x) + (1.0 - positive));
}
