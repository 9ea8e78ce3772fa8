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

export const DEFAULT_TEXTURE_TRANSFORM: TextureTransform = {
  offset: [0, 0, 0],
  scale: 1,
  rotation: [0, 0, 0],
};

/**
 * The column-major mat4 taking an object-space position to the texture position:
 * p_tex = R(rotation) * (scale * normalise(p)) + offset.
 */
export function textureSpaceMatrix(bounds: MeshBounds, transform: TextureTransform = DEFAULT_TEXTURE_TRANSFORM): Float32Array {
  void bounds;
  void transform;
  throw new Error('not yet');
}

/**
 * The column-major mat4 taking object space to the preview's model space: the box's centre
 * to the origin, its largest half-extent to 1. The built-in shapes' cameras
 * (render/framedCamera.ts) then frame the mesh as they frame the sphere of radius 1.
 */
export function meshFrame(bounds: MeshBounds): Float32Array {
  void bounds;
  throw new Error('not yet');
}
