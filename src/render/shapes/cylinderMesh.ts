import type { MeshData } from '../Device';
import { seamGrid, weldNormals } from './weldNormals';

/**
 * The cylinder of radius 1 around +y, y in [-1, 1], with caps. Side: u = angle / 2pi
 * from +z towards +x, v = (y + 1) / 2; caps: uv = xz mapped to [0, 1]^2. The side has
 * `rows` bands and the caps rings, so displacement has vertices to move; the rims'
 * vertices share one normal (weldNormals), so a displaced cylinder has no cracks.
 */
export function cylinderMesh(segments = 96, rows = 48): MeshData {
  const ys = seamGrid(rows);
  // Cap rings from the centre out; the last, a hairline inside the rim, keeps caps flat.
  const radii = seamGrid(rows).filter((r) => r > 0);
  const column = segments + 1;
  const side = column * ys.length;
  const cap = 1 + column * radii.length;
  const n = side + cap * 2;
  const positions = new Float32Array(n * 3);
  const normals = new Float32Array(n * 3);
  const uvs = new Float32Array(n * 2);
  const indices: number[] = [];
  const put = (k: number, p: readonly number[], nrm: readonly number[], uv: readonly number[]) => {
    positions.set(p, k * 3);
    normals.set(nrm, k * 3);
    uvs.set(uv, k * 2);
  };
  const around = (i: number): [number, number] => [
    Math.sin((i / segments) * 2 * Math.PI),
    Math.cos((i / segments) * 2 * Math.PI),
  ];
  ys.forEach((y, j) => {
    for (let i = 0; i <= segments; i++) {
      const [x, z] = around(i);
      put(j * column + i, [x, y, z], [x, 0, z], [i / segments, (y + 1) / 2]);
      if (i < segments && j < ys.length - 1) {
        const a = j * column + i;
        const b = a + column;
        indices.push(a, a + 1, b + 1, a, b + 1, b);
      }
    }
  });
  for (const y of [1, -1]) {
    const base = side + (y > 0 ? 0 : cap);
    put(base, [0, y, 0], [0, y, 0], [0.5, 0.5]);
    radii.forEach((r, ring) => {
      for (let i = 0; i <= segments; i++) {
        const [x, z] = around(i);
        const k = base + 1 + ring * column + i;
        put(k, [x * r, y, z * r], [0, y, 0], [x * r * 0.5 + 0.5, z * r * 0.5 + 0.5]);
        if (i === segments) continue;
        // The top cap faces +y, the bottom -y: opposite windings.
        const quad = ring === 0 ? [base, k, k + 1] : [k - column, k, k + 1, k - column, k + 1, k - column + 1];
        if (y > 0) indices.push(...quad);
        else for (let q = 0; q < quad.length; q += 3) indices.push(quad[q], quad[q + 2], quad[q + 1]);
      }
    });
  }
  weldNormals(positions, normals);
  return { positions, normals, uvs, indices: Uint32Array.from(indices) };
}
