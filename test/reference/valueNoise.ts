/**
 * Lattice value noise in 3D (Ebert, Musgrave, Peachey, Perlin, Worley, "Texturing and
 * Modeling: A Procedural Approach", Peachey's vnoise): a pseudo-random value at each
 * integer lattice point, interpolated across the cell. Here the value of lattice
 * point (X, Y, Z) is the first word of pcg3d(X, Y, Z), its top 24 bits mapped to
 * [-1, 1), and the interpolant is Perlin's 2002 quintic fade, so the result is C2 and
 * lies in [-1, 1]. (Perlin's permutation hash p[p[p[X]+Y]+Z] would give every
 * column along z the lag correlations of the table itself.)
 */
import { fade, lerp } from './improvedNoise';
import { pcg3d } from './pcg3d';

/** The value at lattice point (X, Y, Z), in [-1, 1). */
export function latticeValue(X: number, Y: number, Z: number): number {
  return ((pcg3d(X, Y, Z)[0] >>> 8) * 2) / 16777216 - 1;
}

/** Value noise at (x, y, z), in [-1, 1]. */
export function valueNoise3(x: number, y: number, z: number): number {
  const X = Math.floor(x),
    Y = Math.floor(y),
    Z = Math.floor(z);
  const u = fade(x - X),
    v = fade(y - Y),
    w = fade(z - Z);
  const c = (a: number, b: number, d: number) => latticeValue(X + a, Y + b, Z + d);
  return lerp(
    w,
    lerp(v, lerp(u, c(0, 0, 0), c(1, 0, 0)), lerp(u, c(0, 1, 0), c(1, 1, 0))),
    lerp(v, lerp(u, c(0, 0, 1), c(1, 0, 1)), lerp(u, c(0, 1, 1), c(1, 1, 1))),
  );
}
