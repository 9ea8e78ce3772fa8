/**
 * A TypeScript port of the 2D and 4D functions of Stefan Gustavson's noise1234.c
 * (2003-2005, public domain since 2011): "Improved Noise" as Perlin presented it in
 * 2002, extended by Gustavson to 2D (8 gradients (±1,±2), (±2,±1)) and 4D (the 32
 * edge midpoints of the 4D hypercube: one coordinate 0, three ±1), with Perlin's
 * permutation table and quintic fade. Evaluated in double precision (the C code uses
 * float). Gustavson's output scales (0.507 in 2D, 0.87 in 4D) are kept: they match
 * the value distribution of classic 3D noise.
 */
import { P512 } from './perlinPermutation';
import { fade, lerp } from './improvedNoise';

const perm = P512;

/** noise1234 grad2: 8 gradient directions of length sqrt(5). */
export function grad2(hash: number, x: number, y: number): number {
  const h = hash & 7;
  const u = h < 4 ? x : y;
  const v = h < 4 ? y : x;
  return ((h & 1) !== 0 ? -u : u) + ((h & 2) !== 0 ? -2.0 * v : 2.0 * v);
}

/** noise1234 grad4: 32 gradient directions of length sqrt(3). */
export function grad4(hash: number, x: number, y: number, z: number, t: number): number {
  const h = hash & 31;
  const u = h < 24 ? x : y;
  const v = h < 16 ? y : z;
  const w = h < 8 ? z : t;
  return ((h & 1) !== 0 ? -u : u) + ((h & 2) !== 0 ? -v : v) + ((h & 4) !== 0 ? -w : w);
}

/** noise1234 noise2(x, y). */
export function noise2(x: number, y: number): number {
  let ix0 = Math.floor(x);
  let iy0 = Math.floor(y);
  const fx0 = x - ix0;
  const fy0 = y - iy0;
  const fx1 = fx0 - 1.0;
  const fy1 = fy0 - 1.0;
  const ix1 = (ix0 + 1) & 0xff;
  const iy1 = (iy0 + 1) & 0xff;
  ix0 = ix0 & 0xff;
  iy0 = iy0 & 0xff;
  const t = fade(fy0);
  const s = fade(fx0);
  let nx0 = grad2(perm[ix0 + perm[iy0]], fx0, fy0);
  let nx1 = grad2(perm[ix0 + perm[iy1]], fx0, fy1);
  const n0 = lerp(t, nx0, nx1);
  nx0 = grad2(perm[ix1 + perm[iy0]], fx1, fy0);
  nx1 = grad2(perm[ix1 + perm[iy1]], fx1, fy1);
  const n1 = lerp(t, nx0, nx1);
  return 0.507 * lerp(s, n0, n1);
}

/** noise1234 noise4(x, y, z, w). */
export function noise4(x: number, y: number, z: number, w: number): number {
  const i0 = [Math.floor(x), Math.floor(y), Math.floor(z), Math.floor(w)];
  const f0 = [x - i0[0], y - i0[1], z - i0[2], w - i0[3]];
  const f1 = f0.map((f) => f - 1.0);
  const i1 = i0.map((i) => (i + 1) & 0xff);
  const iw = i0.map((i) => i & 0xff);
  const q = fade(f0[3]);
  const r = fade(f0[2]);
  const t = fade(f0[1]);
  const s = fade(f0[0]);
  // Corner (a, b, c, d) in {0, 1}^4, hashed as perm[ix + perm[iy + perm[iz + perm[iw]]]].
  const corner = (a: number, b: number, c: number, d: number) => {
    const X = a ? i1[0] : iw[0],
      Y = b ? i1[1] : iw[1],
      Z = c ? i1[2] : iw[2],
      W = d ? i1[3] : iw[3];
    const h = perm[X + perm[Y + perm[Z + perm[W]]]];
    return grad4(h, a ? f1[0] : f0[0], b ? f1[1] : f0[1], c ? f1[2] : f0[2], d ? f1[3] : f0[3]);
  };
  const alongW = (a: number, b: number, c: number) => lerp(q, corner(a, b, c, 0), corner(a, b, c, 1));
  const alongZ = (a: number, b: number) => lerp(r, alongW(a, b, 0), alongW(a, b, 1));
  const alongY = (a: number) => lerp(t, alongZ(a, 0), alongZ(a, 1));
  return 0.87 * lerp(s, alongY(0), alongY(1));
}
