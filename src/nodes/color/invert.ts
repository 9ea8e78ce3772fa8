import type { NodeDefinition } from '../types';

/** The negative of a colour. */
const invert: NodeDefinition = {
  type: 'color/invert',
  title: 'Invert',
  category: 'color',
  description: 'Inverts the colour channels (1 - rgb) by a factor; alpha is kept.',
  keywords: ['invert', 'negative', 'complement', 'inverse'],
  shader: 'color/invert',
  inputs: {
    color: { default: [0, 0, 0, 1], widget: 'color' },
    factor: { default: 1, widget: 'slider', min: 0, max: 1 },
  },
};
export default invert;
