// tg_pbr_direct: the glTF metallic-roughness BRDF times NdotL for one directional light
// of unit radiance from l: a Fresnel-weighted Lambert diffuse plus the GGX specular
// F D V (glTF 2.0 specification, Appendix B; the Khronos glTF Sample Viewer's model).
// n, v, l unit vectors; diffuseColor and f0 linear. Range: [0, inf).
vec3 tg_pbr_direct(vec3 n, vec3 v, vec3 l, vec3 diffuseColor, vec3 f0, float alpha) {
    float NdotL = clamp(dot(n, l), 0.0, 1.0);
    if (NdotL <= 0.0) return vec3(0.0);
    vec3 h = normalize(l + v);
    float NdotV = clamp(dot(n, v), 1e-4, 1.0);
    float NdotH = clamp(dot(n, h), 0.0, 1.0);
    vec3 F = tg_fresnel_schlick(f0, clamp(dot(v, h), 0.0, 1.0));
    vec3 diffuse = (vec3(1.0) - F) * diffuseColor / 3.14159265;
    vec3 specular = F * tg_ggx_distribution(NdotH, alpha) * tg_smith_visibility(NdotL, NdotV, alpha);
    return (diffuse + specular) * NdotL;
}
