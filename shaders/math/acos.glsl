// arccosine: acos(x) in radians, x clamped to [-1, 1] first so it is always defined.
// Range: [0, pi].
genType arccosine(genType x) {
    return acos(clamp(x, -1.0, 1.0));
}
