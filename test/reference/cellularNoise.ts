/**
 * Cellular (Worley) noise in 3D: Steven Worley, "A Cellular Texture Basis Function"
 * (SIGGRAPH 1996). One feature point per integer cell, at the cell centre plus
 * jitter * (h - 0.5) where h in [0, 1)^3 is the pcg3d hash of the cell; F1 and F2 are
 * the distances (Euclidean, Manhattan or Chebyshev) to the nearest and second-nearest
 * feature points among the cells the GLSL searches: 3x3x3 around the point's cell, 5x5x5
 * for Manhattan. `cellularBruteForce` searches 5x5x5 cells (7x7x7 for Manhattan), which is
 * exact for any jitter in [0, 1], to measure what the smaller search misses.
 */
import { pcg3d, pcg3dUnit } from './pcg3d';

/** The feature point of integer cell (X, Y, Z) for a jitter in [0, 1]. */
export function featurePoint(X: number, Y: number, Z: number, jitter: number): [number, number, number] {
  const [hx, hy, hz] = pcg3dUnit(X, Y, Z);
  return [X + 0.5 + jitter * (hx - 0.5), Y + 0.5 + jitter * (hy - 0.5), Z + 0.5 + jitter * (hz - 0.5)];
}

/** How cellular noise measures the offset from a point to a feature point. */
export type CellularMetric = 'euclidean' | 'manhattan' | 'chebyshev';

const LENGTH: Record<CellularMetric, (x: number, y: number, z: number) => number> = {
  euclidean: (x, y, z) => Math.hypot(x, y, z),
  manhattan: (x, y, z) => Math.abs(x) + Math.abs(y) + Math.abs(z),
  chebyshev: (x, y, z) => Math.max(Math.abs(x), Math.abs(y), Math.abs(z)),
};

/** Cells the GLSL searches around the point's cell on each axis, per metric. */
const REACH: Record<CellularMetric, number> = { euclidean: 1, manhattan: 2, chebyshev: 1 };

/** F1, F2 and F2 - F1 of the search over cells within `reach` of the point's cell on each axis. */
function cellularSearch(
  x: number,
  y: number,
  z: number,
  jitter: number,
  reach: number,
  metric: CellularMetric,
): Cellular {
  const length = LENGTH[metric];
  const X = Math.floor(x),
    Y = Math.floor(y),
    Z = Math.floor(z);
  let f1 = Infinity,
    f2 = Infinity;
  let nearest: [number, number, number] = [X, Y, Z];
  for (let i = -reach; i <= reach; i++)
    for (let j = -reach; j <= reach; j++)
      for (let k = -reach; k <= reach; k++) {
        const [fx, fy, fz] = featurePoint(X + i, Y + j, Z + k, jitter);
        const d = length(fx - x, fy - y, fz - z);
        if (d < f1) {
          f2 = f1;
          f1 = d;
          nearest = [X + i, Y + j, Z + k];
        } else if (d < f2) f2 = d;
      }
  return [f1, f2, f2 - f1, cellRandom(...nearest)];
}

/** F1, F2, F2 - F1 and the nearest feature point's cell's random value. */
export type Cellular = [number, number, number, number];

/** A cell's random value in [0, 1): the top 24 bits of a second round of pcg3d over its hash. */
export function cellRandom(X: number, Y: number, Z: number): number {
  return (pcg3d(...pcg3d(X, Y, Z))[0] >>> 8) / 16777216;
}

/** Cellular noise as the GLSL computes it: [F1, F2, F2 - F1, cell random] over the 27 neighbouring cells (125 for Manhattan). */
export function cellular3(
  x: number,
  y: number,
  z: number,
  jitter: number,
  metric: CellularMetric = 'euclidean',
): Cellular {
  return cellularSearch(x, y, z, jitter, REACH[metric], metric);
}

/**
 * F1, F2, F2 - F1 and the cell's random value over one more ring of cells than the GLSL searches. Feature points of
 * cells 3 away are at least 2 away in every metric, and F2 < 2 holds unless almost all the
 * neighbouring points are far, so this is the exact answer for every point a test will meet.
 */
export function cellularBruteForce(
  x: number,
  y: number,
  z: number,
  jitter: number,
  metric: CellularMetric = 'euclidean',
): Cellular {
  return cellularSearch(x, y, z, jitter, REACH[metric] + 1, metric);
}
