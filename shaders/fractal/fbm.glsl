// fbm: fractional Brownian motion (Musgrave in Ebert et al., "Texturing and Modeling"):
// sum over octaves i of gain^i * noise(lacunarity^i * (p, w)), where noise is the basis
// chosen in the node's settings (basis_noise; period is scaled with the octave for
// the tileable basis, w feeds 4D bases; each octave shifted off the others' lattice
// alignment by tg_fractal_octave_shift). gain = lacunarity^-H; 0.5 with lacunarity 2
// is the classic 1/f sum. At most 16 octaves. Filtered, each octave estimates its
// average over the pixel rather than its value at the centre (tg_fractal_octave_plan:
// one sample, a grid of samples, or none), keeping the share basis_filter(footprint).x of its
// deviation from the basis's mean (basis_stats().x: 0 for the signed bases), the share
// a box filter over the pixel keeps on average; so minified areas keep the contrast
// and the average a supersampled render has instead of aliasing. Range: about
// +-(1 - gain^octaves) / (1 - gain) times the basis range; [-2, 2] for gain 0.5 and a
// [-1, 1] basis.
float fbm(vec3 p, float w, float octaves, float lacunarity, float gain, vec3 period, bool filtered) {
    float sum = 0.0;
    float f = 1.0;
    float amp = 1.0;
    if (!filtered) {
        // one sample an octave, the same sum as the plan below gives at footprint 0, without
        // its grid loops (llvmpipe ran those several times slower even for one sample)
        for (int i = 0; i < 16; i++) {
            float count = clamp(octaves - float(i), 0.0, 1.0);
            if (count <= 0.0) break;
            sum += count * amp * basis_noise(vec4(p, w) * f + tg_fractal_octave_shift(i), period * f);
            f *= lacunarity;
            amp *= gain;
        }
        return sum;
    }
    float footprint = tg_footprint(p);
    vec3 dx = tg_pixel_dx(p);
    vec3 dy = tg_pixel_dy(p);
    float onset = basis_filter(0.0).z;
    float mean = basis_stats().x;
    for (int i = 0; i < 16; i++) { // a constant bound: a shared graph cannot hang the GPU
        vec3 plan = tg_fractal_octave_plan(octaves, i, footprint * f, onset);
        if (plan.x <= 0.0) break;
        float n = mean;
        if (plan.y > 0.0) {
            n = 0.0;
            vec3 q;
            for (int k = 0; k < 16; k++) {
                if (!tg_fractal_grid_point(k, plan.y, p, dx, dy, q)) break;
                n += basis_noise(vec4(q, w) * f + tg_fractal_octave_shift(i), period * f);
            }
            n /= plan.y * plan.y;
        }
        if (plan.z > 0.0) n = mix(mean, n, basis_filter(plan.z).x);
        sum += plan.x * amp * n;
        f *= lacunarity;
        amp *= gain;
    }
    return sum;
}
