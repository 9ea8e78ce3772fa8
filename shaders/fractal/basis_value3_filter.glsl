// basis_value3_filter: the share of basis_value3's deviation from its mean (x) and of |noise|'s
// from its mean (y) that a box filter over a pixel keeps, where the pixel's footprint
// spans `footprint` lattice cells (tg_footprint): the regression of the box average on
// the value at the box's centre. Measured on Mesa llvmpipe at 2,048 random boxes per
// footprint, every quarter cell up to 4 (scripts/measure-basis-filter.ts; the
// test/nodes fractal filter test re-measures some), then interpolated; it reaches 0 at 4.
// z and w: the footprints at which x and y fall to 3/4, where one sample stops being
// enough (tg_fractal_octave_plan). Range: [0, 1] for x and y, 1 at footprint 0; z, w > 0.
vec4 basis_value3_filter(float footprint) {
    const vec2 table[17] = vec2[17](
        vec2(1.000, 1.000), vec2(0.991, 0.973), vec2(0.963, 0.903), vec2(0.920, 0.811), vec2(0.864, 0.710), vec2(0.799, 0.611),
        vec2(0.729, 0.520), vec2(0.658, 0.442), vec2(0.587, 0.377), vec2(0.519, 0.325), vec2(0.456, 0.284), vec2(0.399, 0.252),
        vec2(0.349, 0.227), vec2(0.305, 0.205), vec2(0.267, 0.186), vec2(0.235, 0.167), vec2(0.208, 0.149)
    );
    return vec4(tg_fractal_filter_table(table, footprint), 1.054, 0.644);
}
