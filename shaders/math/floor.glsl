// round_down: the largest integer <= x (floor), component-wise. Range: integers.
genType round_down(genType x) {
    return floor(x);
}
