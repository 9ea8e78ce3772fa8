// ridged: Musgrave's ridged multifractal (RidgedMultifractal in Ebert et al., "Texturing
// and Modeling", ch. 16): each octave's signal is (offset - |noise|)^2, sharp ridges
// where the noise crosses zero (each octave shifted by tg_fractal_octave_shift),
// weighted by clamp(previous signal * gain, 0, 1) so detail gathers on the ridges, with
// amplitude lacunarity^(-H i). Musgrave's defaults:
// H 1, offset 1, gain 2. At most 16 octaves. Filtered, each octave estimates its signal's
// average over the pixel (tg_fractal_octave_plan: one sample, a grid of samples, or none),
// each sample's deviation from the signal's mean scaled by basis_filter().y; the weight
// it passes on is the average of its samples' clamped weights (clamping an average
// instead lands the sum above its true average). Octaves no sample resolves draw their
// signal, for eight weight chains at once, from two values of |noise| with the basis's
// mean and spread (basis_stats()), taken in all eight orders over any three octaves in
// a row, and the sum averages the chains: so distant areas keep the sum's true average
// (a single chain of mean signals landed about 8% above it). Unfiltered, the chains are
// one. Range: [0, offset^2 * sum of lacunarity^(-H i)]; about [0, 2] for the defaults.
float ridged(vec3 p, float w, float octaves, float lacunarity, float H, float offset, float gain, vec3 period, bool filtered) {
    float sum = 0.0;
    float f = 1.0;
    if (!filtered) {
        // one sample an octave and one chain, the sum the plan below gives at footprint 0,
        // without its grid loop (llvmpipe runs that several times slower even for one sample)
        float weight = 1.0;
        for (int i = 0; i < 16; i++) {
            float count = clamp(octaves - float(i), 0.0, 1.0);
            if (count <= 0.0) break;
            float s = offset - abs(basis_noise(vec4(p, w) * f + tg_fractal_octave_shift(i), period * f));
            s *= s;
            sum += count * s * weight * pow(f, -H);
            weight = clamp(s * weight * gain, 0.0, 1.0);
            f *= lacunarity;
        }
        return sum;
    }
    float footprint = tg_footprint(p);
    vec3 dx = tg_pixel_dx(p);
    vec3 dy = tg_pixel_dy(p);
    float onset = basis_filter(0.0).w;
    vec3 stats = basis_stats();
    float spread = sqrt(max(stats.z - stats.y * stats.y, 0.0));
    float low = offset - stats.y - spread;
    float high = offset - stats.y + spread;
    low *= low; // the signal where |noise| is one spread above its mean
    high *= high; // and one spread below
    float middle = offset * offset - 2.0 * offset * stats.y + stats.z; // the signal's mean
    // While octaves are sampled, every chain holds the same weight (one scalar); the
    // chains part at the first octave no sample resolves, and later ones are not sampled.
    float weight = 1.0;
    vec4 weightA = vec4(1.0);
    vec4 weightB = vec4(1.0);
    bool sampled = true;
    for (int i = 0; i < 16; i++) { // a constant bound: a shared graph cannot hang the GPU
        vec3 plan = tg_fractal_octave_plan(octaves, i, footprint * f, onset);
        if (plan.x <= 0.0) break;
        if (plan.y > 0.0 && sampled) {
            float keep = plan.z > 0.0 ? basis_filter(plan.z).y : 1.0;
            // A sample's signal at its point weights the next octave; its part of the
            // pixel's average, scaled towards the mean by keep, goes in the sum. The weight
            // passed on averages the samples' clamped weights.
            float signal = 0.0;
            float next = 0.0;
            vec3 q;
            for (int k = 0; k < 16; k++) {
                if (!tg_fractal_grid_point(k, plan.y, p, dx, dy, q)) break;
                float s = offset - abs(basis_noise(vec4(q, w) * f + tg_fractal_octave_shift(i), period * f));
                s *= s;
                signal += (keep < 1.0 ? mix(middle, s, keep) : s) * weight;
                next += clamp(s * weight * gain, 0.0, 1.0);
            }
            float samples = plan.y * plan.y;
            sum += plan.x * signal / samples * pow(f, -H);
            weight = next / samples;
            weightA = weightB = vec4(weight);
        } else {
            sampled = false;
            // Chain j takes the high value at octave i where bit (i mod 3) of j is set.
            int bit = i - 3 * (i / 3);
            vec4 drawA = bit == 0 ? vec4(low, high, low, high) : bit == 1 ? vec4(low, low, high, high) : vec4(low);
            vec4 drawB = bit == 2 ? vec4(high) : drawA;
            sum += plan.x * 0.125 * dot(drawA * weightA + drawB * weightB, vec4(1.0)) * pow(f, -H);
            weightA = clamp(drawA * weightA * gain, 0.0, 1.0);
            weightB = clamp(drawB * weightB * gain, 0.0, 1.0);
        }
        f *= lacunarity;
    }
    return sum;
}
