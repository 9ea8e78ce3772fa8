// cellular3: cellular (Worley) noise in 3D, after Steven Worley, "A Cellular Texture
// Basis Function" (SIGGRAPH 1996): one feature point per integer cell at its centre plus
// jitter * (h - 0.5), h in [0, 1)^3 from tg_pcg3d of the cell; f1 and f2 are the
// distances to the nearest and second-nearest feature points, f2_minus_f1 their
// difference (cell borders); cell_random is a random value in [0, 1) for the cell of the
// nearest feature point (the top 24 bits of a second round of tg_pcg3d over that cell's
// hash, so it is independent of the jitter): one shade per cell, for mosaics and stones.
// jitter 0 gives a regular grid, 1 the most irregular cells.
// The node's distance setting binds cellular_metric (Euclidean, Manhattan or Chebyshev:
// round cells, diamonds, squares) and cellular_reach, how many cells around p's cell
// each axis searches: 1 (27 cells) for Euclidean and Chebyshev, which for jitter 1
// found the 125-cell answer at all but a few of 200,000 random points; 2 (125 cells)
// for Manhattan, whose distances are longer (27 cells missed f2 at 0.5% of points).
// Range (jitter 1): Euclidean f1 in [0, about 1.2], f2 in [0, about 1.3]; Manhattan
// about [0, 1.8] and [0, 1.9]; Chebyshev about [0, 1] and [0, 1.1].
void cellular3(vec3 p, float jitter, out float f1, out float f2, out float f2_minus_f1, out float cell_random) {
    vec3 cell = floor(p);
    ivec3 c = ivec3(cell);
    // Positions relative to p's cell keep full precision far from the origin.
    vec3 f = p - cell;
    float d1 = 1e30;
    float d2 = 1e30;
    ivec3 nearest = ivec3(0);
    for (int i = -1; i <= 1; i++) {
        for (int j = -1; j <= 1; j++) {
            for (int k = -1; k <= 1; k++) {
                tg_cellular_keep(cellular_metric(tg_cellular_offset(c, ivec3(i, j, k), f, jitter)), ivec3(i, j, k), d1, d2, nearest);
            }
        }
    }
    // The shell of cells two away, for the metrics that reach it (constant loops: code
    // nodes, and so "edit as code", take only loops that can be shown to end).
    if (cellular_reach() > 1) {
        for (int i = -2; i <= 2; i++) {
            for (int j = -2; j <= 2; j++) {
                for (int k = -2; k <= 2; k++) {
                    if (max(abs(i), max(abs(j), abs(k))) < 2) continue;
                    tg_cellular_keep(cellular_metric(tg_cellular_offset(c, ivec3(i, j, k), f, jitter)), ivec3(i, j, k), d1, d2, nearest);
                }
            }
        }
    }
    f1 = d1;
    f2 = d2;
    f2_minus_f1 = f2 - f1;
    cell_random = float(tg_pcg3d(tg_pcg3d(uvec3(c + nearest))).x >> 8u) * (1.0 / 16777216.0);
}
