// inverse_square_root: 1 / sqrt(x), component-wise; x <= 0 gives 0 instead of inf/NaN.
// Range: [0, inf).
genType inverse_square_root(genType x) {
    genType positive = 1.0 - step(x, genType(0.0));
    // Where x <= 0 inversesqrt sees |x| + 1 >= 1, finite, and the product is 0.
    return positive * inversesqrt(abs(x) + (1.0 - positive));
}
