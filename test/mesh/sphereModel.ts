/** The built-in sphere's own mesh as a glTF primitive, so a test can compare a user's mesh with the shape. */
import { sphereMesh } from '../../src/render/shapes/sphereMesh';
import type { PrimitiveSpec } from './meshFiles';

export function sphereSpec(): PrimitiveSpec {
  const s = sphereMesh();
  return {
    positions: [...s.positions],
    normals: [...s.normals],
    uvs: [...s.uvs],
    indices: [...s.indices!],
  };
}
