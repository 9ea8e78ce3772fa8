// tg_headlight: a colour graph on a solid, lit by the headlight from l: diffuse, nearly
// half of it ambient so the side facing away still shows the texture (material graphs
// take the same light in tg_pbr_shade). n, l unit vectors. Range: [0.45, 1] times color.
vec3 tg_headlight(vec3 color, vec3 n, vec3 l) {
    return color * (0.45 + 0.55 * max(dot(n, l), 0.0));
}
