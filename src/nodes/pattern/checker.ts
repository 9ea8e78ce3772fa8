import type { NodeDefinition } from '../types';

/** A 3D checkerboard mask. */
const checker: NodeDefinition = {
  type: 'pattern/checker',
  title: 'Checker',
  category: 'pattern',
  description: 'A 3D checkerboard: 1 on odd cubes, 0 on even ones (a 2D checker on a plane).',
  keywords: ['checkerboard', 'chess', 'squares', 'tiles', 'cubes'],
  shader: 'pattern/checker',
  inputs: {
    p: {
      default: [0, 0, 0],
      widget: 'vector',
      implicit: 'position',
      description: 'The point to evaluate at: connect a Position or UV. Unconnected, it is the texture position.',
    },
    scale: { default: 4, widget: 'slider', softMin: 0, softMax: 20, description: 'Squares per unit.' },
  },
};
export default checker;
