// cross_product: a x b, perpendicular to both, of length |a||b| sin(angle), right-handed.
// Range: [-|a||b|, |a||b|] per component.
vec3 cross_product(vec3 a, vec3 b) {
    return cross(a, b);
}
