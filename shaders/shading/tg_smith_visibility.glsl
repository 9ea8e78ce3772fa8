// tg_smith_visibility: the height-correlated Smith-GGX visibility term
// V = G / (4 NdotL NdotV) of the glTF BRDF (glTF 2.0 specification, Appendix B; Heitz 2014).
// Range: [0, inf); 0 where both cosines are 0.
float tg_smith_visibility(float NdotL, float NdotV, float alpha) {
    float a2 = alpha * alpha;
    float ggxv = NdotL * sqrt(NdotV * NdotV * (1.0 - a2) + a2);
    float ggxl = NdotV * sqrt(NdotL * NdotL * (1.0 - a2) + a2);
    float ggx = ggxv + ggxl;
    return ggx > 0.0 ? 0.5 / ggx : 0.0;
}
