// magnitude: the Euclidean length |v|. Range: [0, inf).
float magnitude(genType v) {
    return length(v);
}
