// tg_fractal_octave_plan: how a fractal sum evaluates octave i, whose lattice cells the
// pixel footprint spans `footprint` of (tg_footprint(p) times the octave's frequency; 0
// unfiltered); `onset` is the footprint at which one sample keeps only 3/4 of what the
// pixel averages (basis_filter().zw: smaller for bases with finer detail, and for
// |noise|, whose creases are finer than the noise). x = clamp(octaves - i, 0, 1), the
// octave count (a fractional count blends the last octave in smoothly). y = N, the
// samples per axis of an N x N grid over the pixel (tg_fractal_sample_offset) whose
// average estimates the octave's average over the pixel: 1 below the onset; 3 up to
// twice it, where the octave still varies most across the pixel; 2 up to 8 times it
// (and 8 cells); 0 beyond, where the pixel's average is the basis's mean to within a
// few percent of the octave's spread. z = the footprint of one grid sample (the
// pixel's divided by N), at which basis_filter gives the share of a sample's deviation
// from the mean that its part of the pixel keeps. Range: x in [0, 1], y in {0, 1, 2,
// 3}, z >= 0.
vec3 tg_fractal_octave_plan(float octaves, int i, float footprint, float onset) {
    float count = clamp(octaves - float(i), 0.0, 1.0);
    float x = footprint / onset;
    float n = x <= 1.0 ? 1.0 : x <= 2.0 ? 2.0 : x < 8.0 && footprint < 8.0 ? 3.0 : 0.0;
    return vec3(count, n, footprint / max(n, 1.0));
}
