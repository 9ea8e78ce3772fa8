// round_up: the smallest integer >= x (ceil), component-wise. Range: integers.
genType round_up(genType x) {
    return ceil(x);
}
