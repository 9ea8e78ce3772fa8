import type { NodeDefinition } from '../types';

/** Lattice value noise in 3D. */
const value3: NodeDefinition = {
  type: 'noise/value3',
  title: 'Value Noise 3D',
  category: 'noise',
  description:
    'Random values at integer points, smoothly interpolated: softer, blockier noise than gradient noise. Range [-1, 1].',
  keywords: ['value noise', 'lattice noise', 'vnoise', 'random', 'blocky', 'smooth', '3d'],
  reference: 'D. Peachey, lattice value noise, in Ebert et al., Texturing and Modeling: A Procedural Approach',
  shader: 'noise/value3',
  previewRange: [-1, 1],
  inputs: {
    p: {
      default: [0, 0, 0],
      widget: 'vector',
      implicit: 'position',
      description:
        'The point to evaluate at: connect a Position (scaled for smaller features). Unconnected, it is the texture position.',
    },
  },
};
export default value3;
