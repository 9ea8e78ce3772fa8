// arcsine: asin(x) in radians, x clamped to [-1, 1] first so it is always defined.
// Range: [-pi/2, pi/2].
genType arcsine(genType x) {
    return asin(clamp(x, -1.0, 1.0));
}
