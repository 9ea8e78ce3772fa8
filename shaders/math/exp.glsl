// exponential: e^x, component-wise. Range: (0, inf).
genType exponential(genType x) {
    return exp(x);
}
