// tg_fractal_sample_offset: where sample (a, b) of an n x n grid over the pixel lies,
// in pixels from its centre along tg_pixel_dx and tg_pixel_dy: the centre of the grid
// cell, so the grid covers the pixel evenly (0 for n = 1). Range: (-0.5, 0.5) each.
vec2 tg_fractal_sample_offset(int a, int b, float n) {
    return (vec2(float(a), float(b)) + 0.5) / n - 0.5;
}
