// basis_perlin3_filter: the share of basis_perlin3's deviation from its mean (x) and of |noise|'s
// from its mean (y) that a box filter over a pixel keeps, where the pixel's footprint
// spans `footprint` lattice cells (tg_footprint): the regression of the box average on
// the value at the box's centre. Measured on Mesa llvmpipe at 2,048 random boxes per
// footprint, every quarter cell up to 4 (scripts/measure-basis-filter.ts; the
// test/nodes fractal filter test re-measures some), then interpolated; it reaches 0 at 4.
// z and w: the footprints at which x and y fall to 3/4, where one sample stops being
// enough (tg_fractal_octave_plan). Range: [0, 1] for x and y, 1 at footprint 0; z, w > 0.
vec4 basis_perlin3_filter(float footprint) {
    const vec2 table[17] = vec2[17](
        vec2(1.000, 1.000), vec2(0.983, 0.953), vec2(0.933, 0.835), vec2(0.856, 0.683), vec2(0.760, 0.529), vec2(0.655, 0.394),
        vec2(0.548, 0.288), vec2(0.447, 0.209), vec2(0.357, 0.155), vec2(0.281, 0.118), vec2(0.220, 0.093), vec2(0.173, 0.076),
        vec2(0.138, 0.064), vec2(0.112, 0.055), vec2(0.094, 0.048), vec2(0.081, 0.041), vec2(0.071, 0.036)
    );
    return vec4(tg_fractal_filter_table(table, footprint), 0.766, 0.468);
}
