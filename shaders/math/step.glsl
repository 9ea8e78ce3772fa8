// threshold: the step function, 0 where x < edge and 1 where x >= edge
// (GLSL step(edge, x)), component-wise. Range: {0, 1}.
genType threshold(genType edge, genType x) {
    return step(edge, x);
}
