import type { NodeDefinition } from '../types';

/** A brick wall mask with per-brick ids. */
const bricks: NodeDefinition = {
  type: 'pattern/bricks',
  title: 'Bricks',
  category: 'pattern',
  description:
    'A running-bond brick wall in the xy plane: 1 on bricks, 0 on mortar, and a random id in [0, 1) per brick.',
  keywords: ['brick', 'wall', 'masonry', 'tiles', 'mortar', 'pavement'],
  shader: 'pattern/bricks',
  inputs: {
    p: {
      default: [0, 0, 0],
      widget: 'vector',
      implicit: 'position',
      description: 'The point to evaluate at: connect a Position or UV. Unconnected, it is the texture position.',
    },
    brick_width: { default: 0.5, widget: 'slider', min: 0, softMax: 2 },
    brick_height: { default: 0.25, widget: 'slider', min: 0, softMax: 1 },
    mortar: { default: 0.02, widget: 'slider', min: 0, softMax: 0.2, description: 'Joint width.' },
    row_offset: { default: 0.5, widget: 'slider', min: 0, max: 1, description: 'Shift of each row, in brick widths.' },
  },
};
export default bricks;
