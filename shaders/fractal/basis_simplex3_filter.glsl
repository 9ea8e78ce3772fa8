// basis_simplex3_filter: the share of basis_simplex3's deviation from its mean (x) and of |noise|'s
// from its mean (y) that a box filter over a pixel keeps, where the pixel's footprint
// spans `footprint` lattice cells (tg_footprint): the regression of the box average on
// the value at the box's centre. Measured on Mesa llvmpipe at 2,048 random boxes per
// footprint, every quarter cell up to 4 (scripts/measure-basis-filter.ts; the
// test/nodes fractal filter test re-measures some), then interpolated; it reaches 0 at 4.
// z and w: the footprints at which x and y fall to 3/4, where one sample stops being
// enough (tg_fractal_octave_plan). Range: [0, 1] for x and y, 1 at footprint 0; z, w > 0.
vec4 basis_simplex3_filter(float footprint) {
    const vec2 table[17] = vec2[17](
        vec2(1.000, 1.000), vec2(0.959, 0.886), vec2(0.847, 0.643), vec2(0.691, 0.398), vec2(0.526, 0.219), vec2(0.377, 0.113),
        vec2(0.259, 0.059), vec2(0.175, 0.035), vec2(0.119, 0.024), vec2(0.084, 0.019), vec2(0.062, 0.018), vec2(0.048, 0.017),
        vec2(0.038, 0.016), vec2(0.032, 0.014), vec2(0.028, 0.011), vec2(0.025, 0.008), vec2(0.023, 0.006)
    );
    return vec4(tg_fractal_filter_table(table, footprint), 0.493, 0.287);
}
