import type { NodeDefinition } from '../types';

/** A lattice of round dots. */
const dots: NodeDefinition = {
  type: 'pattern/dots',
  title: 'Dots',
  category: 'pattern',
  description: 'A square lattice of round dots in the xy plane: 1 inside a dot, 0 outside.',
  keywords: ['polka dots', 'circles', 'spots', 'halftone', 'points'],
  shader: 'pattern/dots',
  inputs: {
    p: {
      default: [0, 0, 0],
      widget: 'vector',
      implicit: 'position',
      description: 'The point to evaluate at: connect a Position or UV. Unconnected, it is the texture position.',
    },
    scale: { default: 4, widget: 'slider', softMin: 0, softMax: 20, description: 'Dots per unit.' },
    radius: { default: 0.3, widget: 'slider', min: 0, softMax: 0.75, description: 'Fraction of a cell.' },
    softness: { default: 0.02, widget: 'slider', min: 0, softMax: 0.5, description: 'Edge blend, fraction of a cell.' },
  },
};
export default dots;
