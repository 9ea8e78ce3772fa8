import type { NodeDefinition } from '../types';

/** The angle around the z axis as a fraction of a turn. */
const radialGradient: NodeDefinition = {
  type: 'pattern/radial_gradient',
  title: 'Radial Gradient',
  category: 'pattern',
  description: 'The angle around the z axis through a center, from 0 to 1 over a full turn (a sweep).',
  keywords: ['gradient', 'angle', 'angular', 'sweep', 'conic', 'polar'],
  shader: 'pattern/radial_gradient',
  inputs: {
    p: {
      default: [0, 0, 0],
      widget: 'vector',
      implicit: 'position',
      description: 'The point to evaluate at: connect a Position or UV. Unconnected, it is the texture position.',
    },
    center: { default: [0, 0, 0], widget: 'vector' },
  },
};
export default radialGradient;
