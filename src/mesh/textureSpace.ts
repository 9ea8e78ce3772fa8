/**
 * Texture space on a user's mesh. The solid texture is evaluated at the mesh's
 * object-space position normalised to its bounding box: the box's centre at the origin and
 * its largest half-extent 1, like the built-in sphere of radius 1, so a texture looks the
 * same on a small and a large model. The document's transform (offset, scale, rotation)
 * then moves the texture over the mesh.
 */
import type { TextureTransform } from '../graph/types';
import type { MeshBounds } from './surfaceMesh';

export type { TextureTransform };

/** No offset, scale 1, no rotation: the bounding-box normalisation alone. */
export const DEFAULT_TEXTURE_TRANSFORM: TextureTransform = {
  offset: [0, 0, 0],
  scale: 1,
  rotation: [0, 0, 0],
};

/**
 * The column-major mat4 taking an object-space position to the texture position:
 * p_tex = R(rotation) * (scale * normalise(p)) + offset, where normalise is meshFrame and
 * R turns about x, then y, then z.
 */
export function textureSpaceMatrix(
  bounds: MeshBounds,
  transform: TextureTransform = DEFAULT_TEXTURE_TRANSFORM,
): Float32Array {
  const r = rotationMatrix(transform.rotation);
  const { centre, halfExtent } = frameOf(bounds);
  const k = transform.scale / halfExtent;
  const out = new Float32Array(16);
  for (let col = 0; col < 3; col++) for (let row = 0; row < 3; row++) out[col * 4 + row] = r[col * 3 + row] * k;
  for (let row = 0; row < 3; row++) {
    let moved = 0;
    for (let col = 0; col < 3; col++) moved += r[col * 3 + row] * centre[col];
    out[12 + row] = transform.offset[row] - k * moved;
  }
  out[15] = 1;
  return out;
}

/**
 * The column-major mat4 taking object space to the preview's model space: the box's centre
 * to the origin, its largest half-extent to 1. The built-in shapes' cameras
 * (render/framedCamera.ts) then frame the mesh as they frame the sphere of radius 1.
 */
export function meshFrame(bounds: MeshBounds): Float32Array {
  const { centre, halfExtent } = frameOf(bounds);
  const k = 1 / halfExtent;
  return new Float32Array([k, 0, 0, 0, 0, k, 0, 0, 0, 0, k, 0, -centre[0] * k, -centre[1] * k, -centre[2] * k, 1]);
}

/** The box's centre and its largest half-extent (1 for a box of no size, so a lone point stays put). */
function frameOf(bounds: MeshBounds): { centre: [number, number, number]; halfExtent: number } {
  const centre: [number, number, number] = [0, 1, 2].map((c) => (bounds.min[c] + bounds.max[c]) / 2) as never;
  const half = Math.max(...[0, 1, 2].map((c) => (bounds.max[c] - bounds.min[c]) / 2));
  return { centre, halfExtent: half > 0 && Number.isFinite(half) ? half : 1 };
}

/** Rz * Ry * Rx for angles in degrees, column-major 3x3. */
function rotationMatrix(degrees: readonly [number, number, number]): number[] {
  const [x, y, z] = degrees.map((d) => (d * Math.PI) / 180);
  const [cx, sx, cy, sy, cz, sz] = [Math.cos(x), Math.sin(x), Math.cos(y), Math.sin(y), Math.cos(z), Math.sin(z)];
  // Row-major entries of Rz*Ry*Rx, then written column by column.
  const m = [
    [cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx],
    [sz * cy, sz * sy * sx + cz * cx, sz * sy * cx - cz * sx],
    [-sy, cy * sx, cy * cx],
  ];
  return [m[0][0], m[1][0], m[2][0], m[0][1], m[1][1], m[2][1], m[0][2], m[1][2], m[2][2]];
}
