// basis_cellular_f2_minus_f1_filter: the share of basis_cellular_f2_minus_f1's deviation from its mean (x) and of |noise|'s
// from its mean (y) that a box filter over a pixel keeps, where the pixel's footprint
// spans `footprint` lattice cells (tg_footprint): the regression of the box average on
// the value at the box's centre. Measured on Mesa llvmpipe at 2,048 random boxes per
// footprint, every quarter cell up to 4 (scripts/measure-basis-filter.ts; the
// test/nodes fractal filter test re-measures some), then interpolated; it reaches 0 at 4.
// z and w: the footprints at which x and y fall to 3/4, where one sample stops being
// enough (tg_fractal_octave_plan). Range: [0, 1] for x and y, 1 at footprint 0; z, w > 0.
vec4 basis_cellular_f2_minus_f1_filter(float footprint) {
    const vec2 table[17] = vec2[17](
        vec2(1.000, 1.000), vec2(0.935, 0.935), vec2(0.790, 0.790), vec2(0.618, 0.618), vec2(0.454, 0.454), vec2(0.316, 0.316),
        vec2(0.213, 0.213), vec2(0.143, 0.143), vec2(0.100, 0.100), vec2(0.075, 0.075), vec2(0.061, 0.061), vec2(0.053, 0.053),
        vec2(0.047, 0.047), vec2(0.043, 0.043), vec2(0.038, 0.038), vec2(0.033, 0.033), vec2(0.029, 0.029)
    );
    return vec4(tg_fractal_filter_table(table, footprint), 0.397, 0.397);
}
