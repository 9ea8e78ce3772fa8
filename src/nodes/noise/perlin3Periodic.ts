import type { NodeDefinition } from '../types';

/** Tileable Perlin noise: the 2002 algorithm with its lattice wrapped modulo a period. */
const perlin3Periodic: NodeDefinition = {
  type: 'noise/perlin3_periodic',
  title: 'Tileable Perlin Noise',
  category: 'noise',
  description:
    "Perlin's improved noise repeating every `period` units on each axis (rounded to whole lattice cells), for seamless tiles. Range [-1, 1].",
  keywords: ['perlin', 'periodic', 'tileable', 'seamless', 'tiling', 'repeat', 'pnoise', 'wrap'],
  reference:
    'K. Perlin, "Improving Noise", SIGGRAPH 2002, with the lattice wrapped modulo the period (RenderMan pnoise)',
  shader: 'noise/perlin3_periodic',
  previewRange: [-1, 1],
  inputs: {
    p: {
      default: [0, 0, 0],
      widget: 'vector',
      implicit: 'position',
      description:
        'The point to evaluate at: connect a Position (scaled for smaller features). Unconnected, it is the texture position.',
    },
    period: {
      default: [4, 4, 4],
      widget: 'vector',
      min: 1,
      max: 65536,
      step: 1,
      description: 'Repeat length in lattice cells per axis (whole numbers).',
    },
  },
};
export default perlin3Periodic;
