// basis_perlin2_filter: the share of basis_perlin2's deviation from its mean (x) and of |noise|'s
// from its mean (y) that a box filter over a pixel keeps, where the pixel's footprint
// spans `footprint` lattice cells (tg_footprint): the regression of the box average on
// the value at the box's centre. Measured on Mesa llvmpipe at 2,048 random boxes per
// footprint, every quarter cell up to 4 (scripts/measure-basis-filter.ts; the
// test/nodes fractal filter test re-measures some), then interpolated; it reaches 0 at 4.
// z and w: the footprints at which x and y fall to 3/4, where one sample stops being
// enough (tg_fractal_octave_plan). Range: [0, 1] for x and y, 1 at footprint 0; z, w > 0.
vec4 basis_perlin2_filter(float footprint) {
    const vec2 table[17] = vec2[17](
        vec2(1.000, 1.000), vec2(0.978, 0.942), vec2(0.915, 0.799), vec2(0.819, 0.620), vec2(0.701, 0.447), vec2(0.574, 0.306),
        vec2(0.449, 0.204), vec2(0.336, 0.137), vec2(0.239, 0.096), vec2(0.162, 0.072), vec2(0.105, 0.058), vec2(0.066, 0.052),
        vec2(0.042, 0.048), vec2(0.027, 0.045), vec2(0.019, 0.039), vec2(0.015, 0.032), vec2(0.013, 0.024)
    );
    return vec4(tg_fractal_filter_table(table, footprint), 0.669, 0.411);
}
