import type { NodeDefinition } from '../types';

/** Sine stripes; marble when distorted by turbulence. */
const stripes: NodeDefinition = {
  type: 'pattern/stripes',
  title: 'Stripes',
  category: 'pattern',
  description:
    "Parallel sine stripes across a direction, in [0, 1]. Feed turbulence into distortion for marble (the design document's Listing 4).",
  keywords: ['lines', 'bands', 'sine', 'marble', 'waves', 'regular'],
  reference: 'Perlin, "An Image Synthesizer", SIGGRAPH 1985 (marble)',
  shader: 'pattern/stripes',
  inputs: {
    p: {
      default: [0, 0, 0],
      widget: 'vector',
      implicit: 'position',
      description: 'The point to evaluate at: connect a Position or UV. Unconnected, it is the texture position.',
    },
    direction: { default: [1, 0, 0], widget: 'vector' },
    frequency: { default: 4, widget: 'slider', softMin: 0, softMax: 20, description: 'Stripes per unit.' },
    distortion: { default: 0, widget: 'slider', softMin: 0, softMax: 1 },
  },
};
export default stripes;
