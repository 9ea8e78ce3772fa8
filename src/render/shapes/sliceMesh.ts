import type { MeshData } from '../Device';

/**
 * The 2D slice: one quad whose uv spans [0, 1]^2. The plane vertex shader places it over
 * the whole viewport from uv alone and derives tg_position from the slice rectangle.
 * `margin` extends uv to [-margin, 1 + margin]: the slice continued past the image's edges,
 * for draws that need pixels beyond them (a texture set's one-pixel border for bump normals).
 */
export function sliceMesh(margin = 0): MeshData {
  const a = -margin;
  const b = 1 + margin;
  const uvs = new Float32Array([a, a, b, a, b, b, a, a, b, b, a, b]);
  const positions = new Float32Array(18);
  const normals = new Float32Array(18);
  for (let i = 0; i < 6; i++) {
    positions[i * 3] = uvs[i * 2];
    positions[i * 3 + 1] = uvs[i * 2 + 1];
    normals[i * 3 + 2] = 1;
  }
  return { positions, normals, uvs };
}
