import type { NodeDefinition } from '../types';

/** 1 at a center falling to 0 at a radius. */
const sphericalGradient: NodeDefinition = {
  type: 'pattern/spherical_gradient',
  title: 'Spherical Gradient',
  category: 'pattern',
  description: '1 at the center falling linearly to 0 at the radius (a circle on a plane through the center).',
  keywords: ['gradient', 'radial', 'circle', 'sphere', 'falloff', 'vignette', 'distance'],
  shader: 'pattern/spherical_gradient',
  inputs: {
    p: {
      default: [0, 0, 0],
      widget: 'vector',
      implicit: 'position',
      description: 'The point to evaluate at: connect a Position or UV. Unconnected, it is the texture position.',
    },
    center: { default: [0, 0, 0], widget: 'vector' },
    radius: { default: 1, widget: 'slider', min: 0, softMax: 4 },
  },
};
export default sphericalGradient;
