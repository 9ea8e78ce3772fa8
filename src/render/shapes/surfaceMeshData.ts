/**
 * A user's mesh (src/mesh SurfaceMesh) as the device's MeshData: its positions, normals,
 * indices and tangents when the file has them; uvs are zeros when it has none, since every
 * shader declares a_uv.
 */
import type { SurfaceMesh } from '../../mesh/surfaceMesh';
import type { MeshData } from '../Device';

export function surfaceMeshData(mesh: SurfaceMesh): MeshData {
  return {
    positions: mesh.positions,
    normals: mesh.normals,
    uvs: mesh.uvs ?? new Float32Array((mesh.positions.length / 3) * 2),
    indices: mesh.indices,
    ...(mesh.tangents ? { tangents: mesh.tangents } : {}),
  };
}
