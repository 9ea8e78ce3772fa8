/**
 * A user's mesh (src/mesh SurfaceMesh) as the main preview draws it: its geometry, the
 * frame that sizes it like the built-in shapes, the texture-space matrix of its transform,
 * and whether it is dense enough to displace.
 */
import { meshFrame, textureSpaceMatrix, type TextureTransform } from '../../mesh/textureSpace';
import type { SurfaceMesh } from '../../mesh/surfaceMesh';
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
    displaced: denseEnough(mesh, model),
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

/**
 * The finest triangle size, in framed units (the sphere's radius is 1), at which
 * displacement is drawn: about the built-in sphere's (0.04) and the plane's grid. Coarser
 * meshes would show displacement as jagged facets, and torn where vertices are split.
 */
const DISPLACE_TRIANGLE_SIZE = 0.1;

/** Whether the mean triangle of `mesh`, framed, is small enough to displace: sqrt(area / triangles). */
function denseEnough(mesh: SurfaceMesh, model: Float32Array): boolean {
  const p = mesh.positions;
  const ix = mesh.indices;
  let area = 0;
  for (let t = 0; t < ix.length; t += 3) {
    const a = ix[t] * 3;
    const b = ix[t + 1] * 3;
    const c = ix[t + 2] * 3;
    const ux = p[b] - p[a];
    const uy = p[b + 1] - p[a + 1];
    const uz = p[b + 2] - p[a + 2];
    const vx = p[c] - p[a];
    const vy = p[c + 1] - p[a + 1];
    const vz = p[c + 2] - p[a + 2];
    const cx = uy * vz - uz * vy;
    const cy = uz * vx - ux * vz;
    const cz = ux * vy - uy * vx;
    area += 0.5 * Math.sqrt(cx * cx + cy * cy + cz * cz);
  }
  // the frame scales uniformly: areas by its scale squared
  const k2 = model[0] * model[0] + model[1] * model[1] + model[2] * model[2];
  const triangles = ix.length / 3;
  return triangles > 0 && Math.sqrt((area * k2) / triangles) <= DISPLACE_TRIANGLE_SIZE;
}
