// square_root: sqrt(x), component-wise; x < 0 gives 0 (safe, as in Blender). Range: [0, inf).
genType square_root(genType x) {
    return sqrt(max(x, 0.0));
}
