import type { NodeDefinition } from '../types';

/** Grid lines with a width. */
const grid: NodeDefinition = {
  type: 'pattern/grid',
  title: 'Grid',
  category: 'pattern',
  description: 'Lines of a square grid in the xy plane: 1 on lines, 0 in cells.',
  keywords: ['lines', 'tiles', 'graph paper', 'mesh', 'squares', 'wireframe'],
  shader: 'pattern/grid',
  inputs: {
    p: {
      default: [0, 0, 0],
      widget: 'vector',
      implicit: 'position',
      description: 'The point to evaluate at: connect a Position or UV. Unconnected, it is the texture position.',
    },
    scale: { default: 4, widget: 'slider', softMin: 0, softMax: 20, description: 'Cells per unit.' },
    width: { default: 0.1, widget: 'slider', min: 0, max: 1, description: 'Line width as a fraction of a cell.' },
  },
};
export default grid;
