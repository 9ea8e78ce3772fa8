// signum: -1, 0 or 1 by the sign of x, component-wise. Range: {-1, 0, 1}.
genType signum(genType x) {
    return sign(x);
}
