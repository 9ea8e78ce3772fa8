import type { NodeDefinition } from '../types';

/** Improved gradient noise in 4D (Gustavson's noise1234): a 3D point plus w, e.g. time. */
const perlin4: NodeDefinition = {
  type: 'noise/perlin4',
  title: 'Perlin Noise 4D',
  category: 'noise',
  description:
    'Improved gradient noise of a 3D point and a fourth coordinate w (connect Time to animate a solid texture smoothly). Range [-1, 1].',
  keywords: ['perlin', 'gradient noise', 'improved noise', '4d', 'animated', 'time', 'evolving'],
  reference: 'S. Gustavson, noise1234 (2003-2005), 4D extension of K. Perlin, "Improving Noise", SIGGRAPH 2002',
  shader: 'noise/perlin4',
  previewRange: [-1, 1],
  inputs: {
    p: {
      default: [0, 0, 0],
      widget: 'vector',
      implicit: 'position',
      description:
        'The point to evaluate at: connect a Position (scaled for smaller features). Unconnected, it is the texture position.',
    },
    w: {
      default: 0,
      widget: 'slider',
      softMin: 0,
      softMax: 10,
      description: 'Fourth coordinate: connect Time for noise that evolves.',
    },
  },
};
export default perlin4;
