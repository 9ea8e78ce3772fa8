// color_ramp: a transfer function from t to a colour through up to 16 stops
// (ramp_positions[i], ramp_colors[i]), i < ramp_count. Below the first stop and above
// the last the end colours hold. ramp_mode 0: linear between the neighbouring stops;
// 1: constant, the colour of the last stop at or below t; 2: smooth, a smoothstep
// ease between neighbours. Stops need not be sorted. No stops gives transparent black.
// Range: the stop colours (their convex hull).
vec4 color_ramp(float t, vec4 ramp_colors[16], float ramp_positions[16], int ramp_count, int ramp_mode) {
    int n = clamp(ramp_count, 0, 16);
    if (n == 0) return vec4(0.0);
    // lo: the stop with the largest position <= t; hi: the one with the smallest position > t.
    int lo = -1;
    int hi = -1;
    for (int i = 0; i < 16; i++) {
        if (i >= n) break;
        float pos = ramp_positions[i];
        if (pos <= t) {
            if (lo < 0 || pos >= ramp_positions[lo]) lo = i;
        } else if (hi < 0 || pos < ramp_positions[hi]) {
            hi = i;
        }
    }
    if (lo < 0) return ramp_colors[hi];
    if (hi < 0 || ramp_mode == 1) return ramp_colors[lo];
    float f = (t - ramp_positions[lo]) / (ramp_positions[hi] - ramp_positions[lo]);
    if (ramp_mode == 2) f = f * f * (3.0 - 2.0 * f);
    return mix(ramp_colors[lo], ramp_colors[hi], f);
}
