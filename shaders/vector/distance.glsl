// distance_between: the Euclidean distance |a - b|. Range: [0, inf).
float distance_between(genType a, genType b) {
    return length(a - b);
}
