// tg_srgb_encode: linear colour to sRGB-encoded (IEC 61966-2-1), per channel, clamped
// to [0, 1] first (no tone mapping). Range: [0, 1].
vec3 tg_srgb_encode(vec3 c) {
    c = clamp(c, 0.0, 1.0);
    return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}
