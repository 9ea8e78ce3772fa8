/**
 * Area-weighted vertex normals: each triangle adds its unnormalised face normal (whose
 * length is twice its area) to its three vertices, so large faces count more than slivers.
 */

/**
 * Normals for `indices` over `positions`. `shared` maps a vertex to the one it shares a
 * normal with (vertices at one place split only by their uv); absent, each is its own.
 * A vertex in no triangle, or only in degenerate ones, gets (0, 0, 1).
 */
export function vertexNormals(positions: Float32Array, indices: Uint32Array, shared?: Uint32Array): Float32Array {
  const count = positions.length / 3;
  const sums = new Float64Array(count * 3);
  const at = (v: number) => (shared ? shared[v] : v) * 3;
  for (let t = 0; t < indices.length; t += 3) {
    const a = indices[t] * 3;
    const b = indices[t + 1] * 3;
    const c = indices[t + 2] * 3;
    const ux = positions[b] - positions[a];
    const uy = positions[b + 1] - positions[a + 1];
    const uz = positions[b + 2] - positions[a + 2];
    const vx = positions[c] - positions[a];
    const vy = positions[c + 1] - positions[a + 1];
    const vz = positions[c + 2] - positions[a + 2];
    const nx = uy * vz - uz * vy;
    const ny = uz * vx - ux * vz;
    const nz = ux * vy - uy * vx;
    for (let k = 0; k < 3; k++) {
      const o = at(indices[t + k]);
      sums[o] += nx;
      sums[o + 1] += ny;
      sums[o + 2] += nz;
    }
  }
  const normals = new Float32Array(count * 3);
  for (let v = 0; v < count; v++) {
    const o = at(v);
    const length = Math.hypot(sums[o], sums[o + 1], sums[o + 2]);
    if (length > 0 && Number.isFinite(length)) {
      normals[v * 3] = sums[o] / length;
      normals[v * 3 + 1] = sums[o + 1] / length;
      normals[v * 3 + 2] = sums[o + 2] / length;
    } else normals[v * 3 + 2] = 1;
  }
  return normals;
}
