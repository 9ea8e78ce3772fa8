import type { MeshData } from '../Device';

/**
 * The 2D slice: one quad whose uv spans [0, 1]^2. The plane vertex shader places it over
 * the whole viewport from uv alone and derives tg_position from the slice rectangle.
 */
export function sliceMesh(): MeshData {
  const uvs = new Float32Array([0, 0, 1, 0, 1, 1, 0, 0, 1, 1, 0, 1]);
  const positions = new Float32Array(18);
  const normals = new Float32Array(18);
  for (let i = 0; i < 6; i++) {
    positions[i * 3] = uvs[i * 2];
    positions[i * 3 + 1] = uvs[i * 2 + 1];
    normals[i * 3 + 2] = 1;
  }
  return { positions, normals, uvs };
}
