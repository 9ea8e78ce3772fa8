// smooth_step: Hermite interpolation 3t^2 - 2t^3 of t = (x - edge0) / (edge1 - edge0)
// clamped to [0, 1] (GLSL smoothstep, written out so edge0 >= edge1 is defined: then it
// falls from 1 to 0, and equal edges give a hard step), component-wise. Range: [0, 1].
genType smooth_step(genType edge0, genType edge1, genType x) {
    genType span = edge1 - edge0;
    genType degenerate = step(abs(span), genType(0.0));
    genType t = clamp((x - edge0) / (span + degenerate), 0.0, 1.0);
    genType hard = step(edge0, x);
    return mix(t * t * (3.0 - 2.0 * t), hard, degenerate);
}
