// basis_simplex4_filter: the share of basis_simplex4's deviation from its mean (x) and of |noise|'s
// from its mean (y) that a box filter over a pixel keeps, where the pixel's footprint
// spans `footprint` lattice cells (tg_footprint): the regression of the box average on
// the value at the box's centre. Measured on Mesa llvmpipe at 2,048 random boxes per
// footprint, every quarter cell up to 4 (scripts/measure-basis-filter.ts; the
// test/nodes fractal filter test re-measures some), then interpolated; it reaches 0 at 4.
// z and w: the footprints at which x and y fall to 3/4, where one sample stops being
// enough (tg_fractal_octave_plan). Range: [0, 1] for x and y, 1 at footprint 0; z, w > 0.
vec4 basis_simplex4_filter(float footprint) {
    const vec2 table[17] = vec2[17](
        vec2(1.000, 1.000), vec2(0.960, 0.919), vec2(0.851, 0.726), vec2(0.699, 0.508), vec2(0.538, 0.324), vec2(0.394, 0.195),
        vec2(0.280, 0.116), vec2(0.199, 0.074), vec2(0.144, 0.054), vec2(0.109, 0.048), vec2(0.087, 0.048), vec2(0.072, 0.048),
        vec2(0.061, 0.048), vec2(0.053, 0.048), vec2(0.046, 0.048), vec2(0.040, 0.047), vec2(0.036, 0.040)
    );
    return vec4(tg_fractal_filter_table(table, footprint), 0.502, 0.339);
}
