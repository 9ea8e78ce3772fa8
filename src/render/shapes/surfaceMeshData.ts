/**
 * A user's mesh (src/mesh SurfaceMesh) as the device's MeshData: its positions, normals,
 * indices, tangents when the file has them, and uvs (zeros when it has none, since the
 * shaders always declare a_uv).
 */
import type { SurfaceMesh } from '../../mesh/surfaceMesh';
import type { MeshData } from '../Device';

export function surfaceMeshData(mesh: SurfaceMesh): MeshData {
  void mesh;
  throw new Error('not yet');
}
