import type { NodeDefinition } from '../types';

/** Perlin's 2002 improved noise in 3D, equal to his reference ImprovedNoise.java. */
const perlin3: NodeDefinition = {
  type: 'noise/perlin3',
  title: 'Perlin Noise 3D',
  category: 'noise',
  description:
    "Ken Perlin's improved gradient noise of a 3D point, as his 2002 reference code computes it: smooth, band-limited, zero at integer points. Range [-1, 1].",
  keywords: ['perlin', 'gradient noise', 'improved noise', 'solid noise', 'random', 'clouds', '3d'],
  reference: 'K. Perlin, "Improving Noise", SIGGRAPH 2002, and its reference code ImprovedNoise.java',
  shader: 'noise/perlin3',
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
export default perlin3;
