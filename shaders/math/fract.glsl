// fraction: x - floor(x), the fractional part (a sawtooth of period 1), component-wise.
// Range: [0, 1).
genType fraction(genType x) {
    return fract(x);
}
