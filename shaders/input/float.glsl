// constant_float: a number set on the node. Range: any.
float constant_float(float value) {
    return value;
}
