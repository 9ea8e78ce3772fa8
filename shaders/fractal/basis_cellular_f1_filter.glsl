// basis_cellular_f1_filter: the share of basis_cellular_f1's deviation from its mean (x) and of |noise|'s
// from its mean (y) that a box filter over a pixel keeps, where the pixel's footprint
// spans `footprint` lattice cells (tg_footprint): the regression of the box average on
// the value at the box's centre. Measured on Mesa llvmpipe at 2,048 random boxes per
// footprint, every quarter cell up to 4 (scripts/measure-basis-filter.ts; the
// test/nodes fractal filter test re-measures some), then interpolated; it reaches 0 at 4.
// z and w: the footprints at which x and y fall to 3/4, where one sample stops being
// enough (tg_fractal_octave_plan). Range: [0, 1] for x and y, 1 at footprint 0; z, w > 0.
vec4 basis_cellular_f1_filter(float footprint) {
    const vec2 table[17] = vec2[17](
        vec2(1.000, 1.000), vec2(0.973, 0.973), vec2(0.901, 0.901), vec2(0.802, 0.802), vec2(0.688, 0.688), vec2(0.571, 0.571),
        vec2(0.460, 0.460), vec2(0.364, 0.364), vec2(0.284, 0.284), vec2(0.221, 0.221), vec2(0.173, 0.173), vec2(0.137, 0.137),
        vec2(0.111, 0.111), vec2(0.092, 0.092), vec2(0.078, 0.078), vec2(0.068, 0.068), vec2(0.059, 0.059)
    );
    return vec4(tg_fractal_filter_table(table, footprint), 0.629, 0.629);
}
