// tg_srgb_decode: sRGB-encoded colour to linear (IEC 61966-2-1), per channel; values
// outside [0, 1] are clamped. Base colour and emission are sRGB-encoded in texgraph and
// in every exported file; shading happens in linear light. Range: [0, 1].
vec3 tg_srgb_decode(vec3 c) {
    c = clamp(c, 0.0, 1.0);
    return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(vec3(0.04045), c));
}
