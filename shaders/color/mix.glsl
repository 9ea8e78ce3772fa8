// mix_colors: blends colour b over colour a by `factor` with a blend mode, per RGB
// channel: result = mix(a, blend(a, b), factor); alpha = mix(a.a, b.a, factor).
// mode 0 mix: b; 1 multiply: a b; 2 screen: 1 - (1 - a)(1 - b); 3 overlay: 2 a b where
// a < 0.5, else 1 - 2 (1 - a)(1 - b); 4 add: a + b; 5 subtract: a - b;
// 6 difference: |a - b|; 7 darken: min(a, b); 8 lighten: max(a, b) (the formulas of the
// W3C Compositing and Blending spec). Not clamped. Range: [0, 1] for inputs in [0, 1]
// except add and subtract.
vec4 mix_colors(vec4 a, vec4 b, float factor, int mode) {
    vec3 x = a.rgb;
    vec3 y = b.rgb;
    vec3 blended = y;
    if (mode == 1) blended = x * y;
    else if (mode == 2) blended = 1.0 - (1.0 - x) * (1.0 - y);
    else if (mode == 3) blended = mix(2.0 * x * y, 1.0 - 2.0 * (1.0 - x) * (1.0 - y), step(0.5, x));
    else if (mode == 4) blended = x + y;
    else if (mode == 5) blended = x - y;
    else if (mode == 6) blended = abs(x - y);
    else if (mode == 7) blended = min(x, y);
    else if (mode == 8) blended = max(x, y);
    return vec4(mix(x, blended, factor), mix(a.a, b.a, factor));
}
