// lerp: linear interpolation a + (b - a) t (GLSL mix), component-wise; t = 0 gives a,
// t = 1 gives b, and t outside [0, 1] extrapolates. Range: that of a and b for t in [0, 1].
genType lerp(genType a, genType b, genType t) {
    return mix(a, b, t);
}
