// arctangent2: the angle of the point (x, y) in radians, atan(y, x), component-wise;
// (0, 0) gives 0 (GLSL leaves it undefined). Range: [-pi, pi].
genType arctangent2(genType y, genType x) {
    // 1 where both are 0: then atan(0, 1) = 0.
    genType origin = step(abs(x) + abs(y), genType(0.0));
    return atan(y, x + origin);
}
