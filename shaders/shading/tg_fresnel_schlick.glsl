// tg_fresnel_schlick: Schlick's Fresnel approximation from f0 (reflectance at normal
// incidence) towards 1 at grazing angles. Range: [f0, 1].
vec3 tg_fresnel_schlick(vec3 f0, float VdotH) {
    return f0 + (vec3(1.0) - f0) * pow(clamp(1.0 - VdotH, 0.0, 1.0), 5.0);
}
