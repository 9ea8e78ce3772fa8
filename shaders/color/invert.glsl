// invert_color: rgb' = mix(rgb, 1 - rgb, factor): the negative image at factor 1.
// Alpha passes through. Range: [0, 1] for inputs in [0, 1].
vec4 invert_color(vec4 color, float factor) {
    return vec4(mix(color.rgb, 1.0 - color.rgb, factor), color.a);
}
