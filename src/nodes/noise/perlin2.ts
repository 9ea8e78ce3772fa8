import type { NodeDefinition } from '../types';

/** Improved gradient noise in 2D (Gustavson's noise1234). */
const perlin2: NodeDefinition = {
  type: 'noise/perlin2',
  title: 'Perlin Noise 2D',
  category: 'noise',
  description:
    "Improved gradient noise of a 2D point (8 gradient directions, Perlin's table and fade), cheaper than 3D for flat textures. Range [-1, 1].",
  keywords: ['perlin', 'gradient noise', 'improved noise', '2d', 'uv', 'random'],
  reference: 'S. Gustavson, noise1234 (2003-2005), 2D extension of K. Perlin, "Improving Noise", SIGGRAPH 2002',
  shader: 'noise/perlin2',
  previewRange: [-1, 1],
  inputs: {
    p: {
      default: [0, 0],
      widget: 'vector',
      implicit: 'position',
      description:
        'The point to evaluate at: connect a UV or Position (its x and y are used). Unconnected, it is the texture position.',
    },
  },
};
export default perlin2;
