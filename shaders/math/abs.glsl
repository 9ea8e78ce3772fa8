// absolute: |x|, component-wise. Range: [0, inf).
genType absolute(genType x) {
    return abs(x);
}
