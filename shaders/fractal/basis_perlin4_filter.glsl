// basis_perlin4_filter: the share of basis_perlin4's deviation from its mean (x) and of |noise|'s
// from its mean (y) that a box filter over a pixel keeps, where the pixel's footprint
// spans `footprint` lattice cells (tg_footprint): the regression of the box average on
// the value at the box's centre. Measured on Mesa llvmpipe at 2,048 random boxes per
// footprint, every quarter cell up to 4 (scripts/measure-basis-filter.ts; the
// test/nodes fractal filter test re-measures some), then interpolated; it reaches 0 at 4.
// z and w: the footprints at which x and y fall to 3/4, where one sample stops being
// enough (tg_fractal_octave_plan). Range: [0, 1] for x and y, 1 at footprint 0; z, w > 0.
vec4 basis_perlin4_filter(float footprint) {
    const vec2 table[17] = vec2[17](
        vec2(1.000, 1.000), vec2(0.985, 0.960), vec2(0.940, 0.858), vec2(0.872, 0.725), vec2(0.786, 0.586), vec2(0.690, 0.458),
        vec2(0.593, 0.352), vec2(0.500, 0.268), vec2(0.415, 0.205), vec2(0.342, 0.158), vec2(0.280, 0.125), vec2(0.229, 0.102),
        vec2(0.190, 0.086), vec2(0.159, 0.073), vec2(0.135, 0.064), vec2(0.117, 0.056), vec2(0.103, 0.050)
    );
    return vec4(tg_fractal_filter_table(table, footprint), 0.814, 0.515);
}
