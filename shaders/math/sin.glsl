// sine: sin(x), x in radians, component-wise. Range: [-1, 1].
genType sine(genType x) {
    return sin(x);
}
