// maximum: the larger of a and b, component-wise. Range: that of the inputs.
genType maximum(genType a, genType b) {
    return max(a, b);
}
