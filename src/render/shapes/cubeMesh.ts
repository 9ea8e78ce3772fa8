import type { MeshData } from '../Device';
import { seamGrid, weldNormals } from './weldNormals';

/** Face normals and the in-face axes (u, v) with u x v = normal, so faces wind counter-clockwise outside. */
const FACES: readonly (readonly [readonly number[], readonly number[], readonly number[]])[] = [
  [
    [1, 0, 0],
    [0, 0, -1],
    [0, 1, 0],
  ],
  [
    [-1, 0, 0],
    [0, 0, 1],
    [0, 1, 0],
  ],
  [
    [0, 1, 0],
    [1, 0, 0],
    [0, 0, -1],
  ],
  [
    [0, -1, 0],
    [1, 0, 0],
    [0, 0, 1],
  ],
  [
    [0, 0, 1],
    [1, 0, 0],
    [0, 1, 0],
  ],
  [
    [0, 0, -1],
    [-1, 0, 0],
    [0, 1, 0],
  ],
];

/**
 * The cube [-1, 1]^3, each face a grid of segments x segments cells (so displacement has
 * vertices to move) with its own normal; each face's uv spans [0, 1]^2. Vertices on edges
 * and corners share one normal (weldNormals), so a displaced cube has no cracks.
 */
export function cubeMesh(segments = 48): MeshData {
  const grid = seamGrid(segments);
  const side = grid.length;
  const perFace = side * side;
  const positions = new Float32Array(6 * perFace * 3);
  const normals = new Float32Array(6 * perFace * 3);
  const uvs = new Float32Array(6 * perFace * 2);
  const indices = new Uint32Array(6 * (side - 1) * (side - 1) * 6);
  let t = 0;
  FACES.forEach(([n, u, v], f) => {
    for (let j = 0; j < side; j++) {
      for (let i = 0; i < side; i++) {
        const k = f * perFace + j * side + i;
        for (let c = 0; c < 3; c++) {
          positions[k * 3 + c] = n[c] + grid[i] * u[c] + grid[j] * v[c];
          normals[k * 3 + c] = n[c];
        }
        uvs[k * 2] = (grid[i] + 1) / 2;
        uvs[k * 2 + 1] = (grid[j] + 1) / 2;
        if (i < side - 1 && j < side - 1) {
          const a = k;
          const b = k + side;
          indices.set([a, a + 1, b + 1, a, b + 1, b], t);
          t += 6;
        }
      }
    }
  });
  weldNormals(positions, normals);
  return { positions, normals, uvs, indices };
}
