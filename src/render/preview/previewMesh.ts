/**
 * A user's mesh (src/mesh SurfaceMesh) as the main preview draws it: its geometry, the
 * frame that sizes it like the built-in shapes, the texture-space matrix of its transform,
 * and whether it is dense enough to displace.
 */
import { meshFrame, textureSpaceMatrix, type TextureTransform } from '../../mesh/textureSpace';
import type { SurfaceMesh } from '../../mesh/surfaceMesh';
import { displacesMesh } from '../meshDisplacement';
import { surfaceMeshData } from '../shapes/surfaceMeshData';
import type { PreviewMesh } from './MainPreview';

/** The main preview's form of `mesh`, its texture placed by `transform` (the bounding box alone when absent). */
export function previewMesh(mesh: SurfaceMesh, transform?: TextureTransform): PreviewMesh {
  const model = meshFrame(mesh.bounds);
  return {
    name: mesh.name,
    data: surfaceMeshData(mesh),
    model,
    textureSpace: textureSpaceMatrix(mesh.bounds, transform),
    radius: framedRadius(mesh.positions, model),
    displaced: displacesMesh(mesh),
  };
}

/** The farthest vertex from the origin after `model` (column-major mat4). */
function framedRadius(positions: Float32Array, model: Float32Array): number {
  let max = 0;
  for (let i = 0; i < positions.length; i += 3) {
    const x = positions[i];
    const y = positions[i + 1];
    const z = positions[i + 2];
    const mx = model[0] * x + model[4] * y + model[8] * z + model[12];
    const my = model[1] * x + model[5] * y + model[9] * z + model[13];
    const mz = model[2] * x + model[6] * y + model[10] * z + model[14];
    max = Math.max(max, mx * mx + my * my + mz * mz);
  }
  return Math.sqrt(max) || 1;
}
