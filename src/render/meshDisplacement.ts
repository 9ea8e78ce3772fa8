/**
 * Whether a user's mesh is dense enough to be displaced. Displacement moves vertices, so it
 * shows relief only as fine as the triangles: on a coarse mesh (a 12-triangle box) it
 * would tear the faces into spikes. The rule is the triangle density in the framed space
 * (meshFrame: the largest half-extent 1, like the built-in sphere of radius 1):
 * triangles per unit of surface area. The built-in sphere has 9,216 triangles on 4 pi,
 * about 730 per unit; a mesh with at least a third of that, MIN_DISPLACEMENT_DENSITY
 * (triangle edges about a tenth of the half-extent), is displaced, a coarser one only shaded.
 */
import type { SurfaceMesh } from '../mesh/surfaceMesh';

/** Triangles per unit of framed surface area from which a mesh is displaced. */
export const MIN_DISPLACEMENT_DENSITY = 250;

/** Triangles per unit of surface area once the mesh is framed (largest half-extent 1). */
export function meshDensity(mesh: SurfaceMesh): number {
  const { positions: p, indices } = mesh;
  let area = 0;
  for (let t = 0; t < indices.length; t += 3) {
    const a = indices[t] * 3;
    const b = indices[t + 1] * 3;
    const c = indices[t + 2] * 3;
    const ux = p[b] - p[a];
    const uy = p[b + 1] - p[a + 1];
    const uz = p[b + 2] - p[a + 2];
    const vx = p[c] - p[a];
    const vy = p[c + 1] - p[a + 1];
    const vz = p[c + 2] - p[a + 2];
    area += Math.hypot(uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx) / 2;
  }
  const half = Math.max(...[0, 1, 2].map((k) => (mesh.bounds.max[k] - mesh.bounds.min[k]) / 2)) || 1;
  const framedArea = area / (half * half);
  return framedArea > 0 ? indices.length / 3 / framedArea : 0;
}

/** Whether the mesh is displaced by the graph (see MIN_DISPLACEMENT_DENSITY). */
export function displacesMesh(mesh: SurfaceMesh): boolean {
  return meshDensity(mesh) >= MIN_DISPLACEMENT_DENSITY;
}
