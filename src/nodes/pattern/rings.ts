import type { NodeDefinition } from '../types';

/** Concentric rings around an axis; wood when distorted. */
const rings: NodeDefinition = {
  type: 'pattern/rings',
  title: 'Rings',
  category: 'pattern',
  description:
    'Concentric rings around an axis, in [0, 1], with the ring index; feed noise into distortion for wood grain.',
  keywords: ['wood', 'concentric', 'circles', 'tree', 'growth rings', 'cylinder'],
  reference: 'Perlin 1985; Ebert et al., Texturing and Modeling (wood)',
  shader: 'pattern/rings',
  inputs: {
    p: {
      default: [0, 0, 0],
      widget: 'vector',
      implicit: 'position',
      description: 'The point to evaluate at: connect a Position or UV. Unconnected, it is the texture position.',
    },
    axis: { default: [0, 0, 1], widget: 'vector' },
    frequency: { default: 4, widget: 'slider', softMin: 0, softMax: 20, description: 'Rings per unit of radius.' },
    distortion: { default: 0, widget: 'slider', softMin: 0, softMax: 1 },
  },
};
export default rings;
