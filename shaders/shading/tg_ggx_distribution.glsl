// tg_ggx_distribution: the GGX / Trowbridge-Reitz normal distribution D(h) of the glTF
// metallic-roughness BRDF (glTF 2.0 specification, Appendix B), alpha = roughness^2.
// Range: [0, inf).
float tg_ggx_distribution(float NdotH, float alpha) {
    float a2 = alpha * alpha;
    float f = NdotH * NdotH * (a2 - 1.0) + 1.0;
    return a2 / (3.14159265 * f * f);
}
