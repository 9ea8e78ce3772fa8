// basis_cellular_f2_filter: the share of basis_cellular_f2's deviation from its mean (x) and of |noise|'s
// from its mean (y) that a box filter over a pixel keeps, where the pixel's footprint
// spans `footprint` lattice cells (tg_footprint): the regression of the box average on
// the value at the box's centre. Measured on Mesa llvmpipe at 2,048 random boxes per
// footprint, every quarter cell up to 4 (scripts/measure-basis-filter.ts; the
// test/nodes fractal filter test re-measures some), then interpolated; it reaches 0 at 4.
// z and w: the footprints at which x and y fall to 3/4, where one sample stops being
// enough (tg_fractal_octave_plan). Range: [0, 1] for x and y, 1 at footprint 0; z, w > 0.
vec4 basis_cellular_f2_filter(float footprint) {
    const vec2 table[17] = vec2[17](
        vec2(1.000, 1.000), vec2(0.967, 0.967), vec2(0.891, 0.891), vec2(0.796, 0.796), vec2(0.697, 0.697), vec2(0.604, 0.604),
        vec2(0.519, 0.519), vec2(0.443, 0.443), vec2(0.374, 0.374), vec2(0.312, 0.312), vec2(0.258, 0.258), vec2(0.212, 0.212),
        vec2(0.173, 0.173), vec2(0.142, 0.142), vec2(0.117, 0.117), vec2(0.097, 0.097), vec2(0.082, 0.082)
    );
    return vec4(tg_fractal_filter_table(table, footprint), 0.608, 0.608);
}
