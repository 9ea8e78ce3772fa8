import type { MeshData } from '../Device';
import { sliceMesh } from './sliceMesh';
import { sphereMesh } from './sphereMesh';
import { cubeMesh } from './cubeMesh';
import { cylinderMesh } from './cylinderMesh';

/** The preview shapes: the 2D slice and three solids centred on the origin. */
export type Shape = 'slice' | 'sphere' | 'cube' | 'cylinder';

/** Every shape, in menu order. */
export const SHAPES: readonly Shape[] = ['slice', 'sphere', 'cube', 'cylinder'];

/**
 * Why `name` is not a shape, in words, or null when it is one. "plane" was the 2D slice's
 * name; the editor's Plane is a 3D plane, so the slice has its own name now.
 */
export function shapeProblem(name: unknown): string | null {
  if ((SHAPES as readonly unknown[]).includes(name)) return null;
  if (name === 'plane')
    return 'the shape "plane" is now called "slice" (the 2D slice); the editor\'s Plane is a 3D plane, which renders do not draw';
  return `the shape must be one of ${SHAPES.join(', ')}; got ${JSON.stringify(name)}`;
}

/** The mesh of a shape (object space: tg_position is the vertex position). */
export function shapeMesh(shape: Shape): MeshData {
  switch (shape) {
    case 'slice':
      return sliceMesh();
    case 'sphere':
      return sphereMesh();
    case 'cube':
      return cubeMesh();
    case 'cylinder':
      return cylinderMesh();
  }
}
