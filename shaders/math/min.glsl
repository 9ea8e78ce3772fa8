// minimum: the smaller of a and b, component-wise. Range: that of the inputs.
genType minimum(genType a, genType b) {
    return min(a, b);
}
