// tg_fractal_octave_shift: where octave i of a fractal sum samples its basis from, added
// to (p, w) times the octave's frequency: the fractional parts of (i + 1) times the
// R4 sequence's constants (Roberts, "The Unreasonable Effectiveness of Quasirandom
// Sequences", 2018), so no two octaves share a lattice alignment. Unshifted, with
// lacunarity 2 every octave of a slice at z = 0 (and w = 0) lies on one of its lattice
// planes, where the noise and its statistics are not those over space that filtering
// fades octaves to (turbulence and ridged landed up to 0.03 off the supersampled mean),
// and every octave of Perlin noise is 0 at the origin. A constant shift keeps a tileable
// basis's period. Range: [0, 1) each.
vec4 tg_fractal_octave_shift(int i) {
    return fract(vec4(0.7548777, 0.5698403, 0.4301597, 0.3250296) * float(i + 1));
}
