// basis_simplex2_filter: the share of basis_simplex2's deviation from its mean (x) and of |noise|'s
// from its mean (y) that a box filter over a pixel keeps, where the pixel's footprint
// spans `footprint` lattice cells (tg_footprint): the regression of the box average on
// the value at the box's centre. Measured on Mesa llvmpipe at 2,048 random boxes per
// footprint, every quarter cell up to 4 (scripts/measure-basis-filter.ts; the
// test/nodes fractal filter test re-measures some), then interpolated; it reaches 0 at 4.
// z and w: the footprints at which x and y fall to 3/4, where one sample stops being
// enough (tg_fractal_octave_plan). Range: [0, 1] for x and y, 1 at footprint 0; z, w > 0.
vec4 basis_simplex2_filter(float footprint) {
    const vec2 table[17] = vec2[17](
        vec2(1.000, 1.000), vec2(0.944, 0.826), vec2(0.794, 0.502), vec2(0.595, 0.239), vec2(0.397, 0.112), vec2(0.237, 0.072),
        vec2(0.125, 0.056), vec2(0.059, 0.045), vec2(0.023, 0.036), vec2(0.006, 0.032), vec2(0.000, 0.027), vec2(0.000, 0.022),
        vec2(0.000, 0.019), vec2(0.000, 0.017), vec2(0.000, 0.014), vec2(0.000, 0.012), vec2(0.000, 0.011)
    );
    return vec4(tg_fractal_filter_table(table, footprint), 0.407, 0.216);
}
