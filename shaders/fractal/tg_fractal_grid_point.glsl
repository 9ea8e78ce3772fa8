// tg_fractal_grid_point: sample k of the n x n grid over the pixel at p whose average a
// fractal sum takes for an octave (tg_fractal_octave_plan's y), as q: the centre of grid
// cell (k / n, k mod n), in pixels from p along tg_pixel_dx (dx) and tg_pixel_dy (dy), so
// the grid covers the pixel evenly (p itself for n = 1). False once k >= n * n: the
// sums' one sample loop, `for (k...) { if (!tg_fractal_grid_point(...)) break; ... }`,
// ends there. Range: q within half a pixel of p along dx and dy.
bool tg_fractal_grid_point(int k, float n, vec3 p, vec3 dx, vec3 dy, out vec3 q) {
    q = p;
    int m = int(n);
    if (k >= m * m) return false;
    int a = k / m;
    vec2 o = (vec2(float(a), float(k - a * m)) + 0.5) / n - 0.5;
    q = p + o.x * dx + o.y * dy;
    return true;
}
