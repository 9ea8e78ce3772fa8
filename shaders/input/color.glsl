// constant_color: a linear RGBA colour set on the node. Range: [0, 1] per channel.
vec4 constant_color(vec4 color) {
    return color;
}
