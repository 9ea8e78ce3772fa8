/**
 * Gives vertices that share a position (a cube's edges and corners, a cylinder's rims)
 * one normal: the normalised sum of their distinct normals. Displacement moves a vertex
 * along its normal, so vertices at one place with different normals would move apart and
 * open cracks along the seams; welded, they move together and the surface stays closed.
 */

/** Rounds a coordinate so positions computed along different faces compare equal. */
const key = (p: Float32Array, i: number): string =>
  `${Math.round(p[i] * 1e5)},${Math.round(p[i + 1] * 1e5)},${Math.round(p[i + 2] * 1e5)}`;

/** Rewrites `normals` in place (three floats per vertex) so coincident vertices share one normal. */
export function weldNormals(positions: Float32Array, normals: Float32Array): void {
  const groups = new Map<string, number[]>();
  for (let i = 0; i < positions.length; i += 3) {
    const k = key(positions, i);
    const group = groups.get(k);
    if (group) group.push(i);
    else groups.set(k, [i]);
  }
  for (const group of groups.values()) {
    if (group.length < 2) continue;
    const distinct = new Map<string, number>();
    for (const i of group) distinct.set(key(normals, i), i);
    if (distinct.size < 2) continue;
    const sum = [0, 0, 0];
    for (const i of distinct.values()) for (let c = 0; c < 3; c++) sum[c] += normals[i + c];
    const length = Math.hypot(sum[0], sum[1], sum[2]) || 1;
    for (const i of group) for (let c = 0; c < 3; c++) normals[i + c] = sum[c] / length;
  }
}

/**
 * Grid coordinates over [-1, 1]: `segments` cells, the outermost EDGE wide, so the band
 * where a welded seam normal blends into the face's own normal is a hairline and faces
 * still shade flat up to their edges.
 */
export function seamGrid(segments: number, edge = 0.004): number[] {
  const inner = segments - 2;
  const out = [-1];
  for (let k = 0; k <= inner; k++) out.push(-1 + edge + (k / inner) * 2 * (1 - edge));
  out.push(1);
  return out;
}
