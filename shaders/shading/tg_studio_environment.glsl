// tg_studio_environment: the preview's environment, built in GLSL (no HDR file): a sky
// gradient over a darker ground (+y up) and three soft lights, seen through a lobe of
// GGX roughness `roughness` around dir. Prefiltering is approximated in closed form:
// the gradient's transition and each light's lobe widen with alpha = roughness^2, the
// lights keeping their power (a wider lobe is dimmer), so roughness 1 gives about the
// cosine-weighted irradiance of the sky. Linear radiance. Range: [0, about 4].
vec3 tg_studio_environment(vec3 dir, float roughness) {
    float a = roughness * roughness;
    float w = 0.2 + 0.8 * a;
    vec3 ground = vec3(0.09, 0.08, 0.07);
    vec3 horizon = vec3(0.55, 0.58, 0.62);
    vec3 zenith = vec3(0.28, 0.42, 0.70);
    float y = dir.y;
    vec3 sky = mix(horizon, zenith, smoothstep(0.0, 1.0, y / (1.0 + a)));
    vec3 env = mix(ground, sky, smoothstep(-w, w, y));
    // Key, fill and rim lights: direction, colour, angular size (cosine units).
    vec3 dirs[3] = vec3[3](normalize(vec3(0.6, 0.7, 0.5)), normalize(vec3(-0.8, 0.3, 0.4)), normalize(vec3(0.0, 0.4, -1.0)));
    vec3 colors[3] = vec3[3](vec3(3.0, 2.85, 2.6), vec3(0.9, 1.0, 1.2), vec3(1.6, 1.6, 1.6));
    for (int i = 0; i < 3; i++) {
        float size = 0.02;
        float k = size + 2.0 * a * a + 0.5 * a;
        env += colors[i] * (size / k) * exp((dot(dir, dirs[i]) - 1.0) / k);
    }
    return env;
}
