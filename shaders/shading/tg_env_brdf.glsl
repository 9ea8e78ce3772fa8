// tg_env_brdf: the split-sum environment BRDF scale and bias (f0 * x + y) for GGX, as
// Karis' analytic fit ("Physically Based Shading on Mobile", 2014) instead of a lookup
// texture. Range: about [0, 1].
vec2 tg_env_brdf(float roughness, float NdotV) {
    vec4 r = roughness * vec4(-1.0, -0.0275, -0.572, 0.022) + vec4(1.0, 0.0425, 1.04, -0.04);
    float a004 = min(r.x * r.x, exp2(-9.28 * NdotV)) * r.x + r.y;
    return vec2(-1.04, 1.04) * a004 + r.zw;
}
