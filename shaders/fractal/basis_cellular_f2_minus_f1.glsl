// basis_cellular_f2_minus_f1: fractal-sum basis: f2_minus_f1 of cellular3 at q.xyz with jitter 1. Every
// basis_* function has the signature float(vec4 q, vec3 period) that fbm, turbulence
// and ridged call as basis_noise. Range: that of cellular3's f2_minus_f1.
float basis_cellular_f2_minus_f1(vec4 q, vec3 period) {
    float f1, f2, f2_minus_f1, cell_random;
    cellular3(q.xyz, 1.0, f1, f2, f2_minus_f1, cell_random);
    return f2_minus_f1;
}
