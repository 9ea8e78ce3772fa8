// tg_pbr_shade: the glTF metallic-roughness material lit as the main preview lights it:
// a headlight of radiance 1.6 from l, and tg_studio_environment (diffuse from its fully
// blurred lobe around n, specular from its lobe around the reflection, scaled by the
// split-sum tg_env_brdf), the ambient part times occlusion, plus emission. baseColor,
// emission linear; n, v, l unit vectors in one space (+y up for the environment).
// Range: linear radiance, [0, inf).
vec3 tg_pbr_shade(vec3 baseColor, float roughness, float metallic, float occlusion, vec3 emission, vec3 n, vec3 v, vec3 l) {
    float r = clamp(roughness, 0.03, 1.0);
    float alpha = r * r;
    vec3 diffuseColor = baseColor * (1.0 - metallic);
    vec3 f0 = mix(vec3(0.04), baseColor, metallic);
    float NdotV = clamp(dot(n, v), 1e-4, 1.0);
    vec3 direct = 1.6 * tg_pbr_direct(n, v, l, diffuseColor, f0, alpha);
    vec2 ab = tg_env_brdf(r, NdotV);
    vec3 specular = tg_studio_environment(reflect(-v, n), r) * (f0 * ab.x + ab.y);
    vec3 diffuse = tg_studio_environment(n, 1.0) * diffuseColor;
    return direct + occlusion * (diffuse + specular) + emission;
}
