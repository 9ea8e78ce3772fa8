// turbulence: Perlin's turbulence, after "An Image Synthesizer" (SIGGRAPH 1985): the sum over
// octaves i of gain^i * |noise(lacunarity^i * (p, w))| for the basis chosen in the
// node's settings (basis_noise), each octave shifted by tg_fractal_octave_shift. The
// absolute value puts creases where the noise crosses zero (marble veins, fire). At most 16 octaves. Filtered, each octave
// estimates the average of |noise| over the pixel (tg_fractal_octave_plan: one sample,
// a grid of samples, or none), keeping the share basis_filter(footprint).y of its deviation
// from the basis's mean |noise| (basis_stats().y: 0.22 for Perlin 3D, measured on
// Mesa), the share a box filter over the pixel keeps on average; so distant areas keep
// the sum's average and the contrast of a supersampled render. Range: [0, about
// (1 - gain^octaves) / (1 - gain) times the basis range]; about [0, 1.2] for gain 0.5
// and Perlin noise.
float turbulence(vec3 p, float w, float octaves, float lacunarity, float gain, vec3 period, bool filtered) {
    float sum = 0.0;
    float f = 1.0;
    float amp = 1.0;
    if (!filtered) {
        // one sample an octave, the sum the plan below gives at footprint 0, without its
        // grid loop (llvmpipe runs that several times slower even for one sample)
        for (int i = 0; i < 16; i++) {
            float count = clamp(octaves - float(i), 0.0, 1.0);
            if (count <= 0.0) break;
            sum += count * amp * abs(basis_noise(vec4(p, w) * f + tg_fractal_octave_shift(i), period * f));
            f *= lacunarity;
            amp *= gain;
        }
        return sum;
    }
    float footprint = tg_footprint(p);
    vec3 dx = tg_pixel_dx(p);
    vec3 dy = tg_pixel_dy(p);
    float onset = basis_filter(0.0).w;
    float mean = basis_stats().y;
    for (int i = 0; i < 16; i++) { // a constant bound: a shared graph cannot hang the GPU
        vec3 plan = tg_fractal_octave_plan(octaves, i, footprint * f, onset);
        if (plan.x <= 0.0) break;
        float n = mean;
        if (plan.y > 0.0) {
            n = 0.0;
            vec3 q;
            for (int k = 0; k < 16; k++) {
                if (!tg_fractal_grid_point(k, plan.y, p, dx, dy, q)) break;
                n += abs(basis_noise(vec4(q, w) * f + tg_fractal_octave_shift(i), period * f));
            }
            n /= plan.y * plan.y;
        }
        if (plan.z > 0.0) n = mix(mean, n, basis_filter(plan.z).y);
        sum += plan.x * amp * n;
        f *= lacunarity;
        amp *= gain;
    }
    return sum;
}
