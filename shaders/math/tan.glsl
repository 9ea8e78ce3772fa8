// tangent: tan(x), x in radians, component-wise. Range: any (poles at pi/2 + k pi).
genType tangent(genType x) {
    return tan(x);
}
