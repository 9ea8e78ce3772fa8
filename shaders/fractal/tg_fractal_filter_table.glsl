// tg_fractal_filter_table: a basis_*_filter table (entries at footprints 0, 0.25, ... 4
// lattice cells) read at `footprint` by linear interpolation, tapered to 0 from 3 to 4
// cells so an octave's share ends where its samples stop (tg_fractal_octave_plan).
// Range: that of the table's entries.
vec2 tg_fractal_filter_table(vec2 table[17], float footprint) {
    float t = clamp(footprint * 4.0, 0.0, 16.0);
    int i = min(int(t), 15);
    // Below a quarter cell the share falls with the square of the footprint (a box's
    // average departs from its centre's value by the noise's curvature times the
    // footprint squared), not linearly: a line there fades the finest sampled octaves
    // several times too much.
    float s = t - float(i);
    return mix(table[i], table[i + 1], i == 0 ? s * s : s) * (1.0 - smoothstep(3.0, 4.0, footprint));
}
