// constant_vector: a 3-component vector set on the node. Range: any.
vec3 constant_vector(vec3 value) {
    return value;
}
