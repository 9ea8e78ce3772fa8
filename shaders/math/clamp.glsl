// clamp_between: x limited to [low, high] (GLSL clamp), component-wise; when low > high
// the result is high. Range: [low, high].
genType clamp_between(genType x, genType low, genType high) {
    return min(max(x, low), high);
}
