import type { NodeDefinition } from '../types';

/** p rotated by XYZ Euler angles in degrees. */
const rotateEuler: NodeDefinition = {
  type: 'coord/rotate_euler',
  title: 'Rotate (Euler)',
  category: 'coord',
  description:
    "Rotates the coordinates about a center by Euler angles in degrees: about X, then Y, then Z (world axes, Blender's XYZ order).",
  keywords: ['rotation', 'euler', 'angles', 'orient', 'mapping'],
  shader: 'coord/rotate_euler',
  inputs: {
    p: {
      default: [0, 0, 0],
      widget: 'vector',
      implicit: 'position',
      description: 'The point to evaluate at: connect a Position or UV. Unconnected, it is the texture position.',
    },
    angles: {
      default: [0, 0, 0],
      widget: 'vector',
      softMin: -180,
      softMax: 180,
      description: 'Degrees about X, Y and Z.',
    },
    center: { default: [0, 0, 0], widget: 'vector', description: 'The point that stays in place.' },
  },
};
export default rotateEuler;
