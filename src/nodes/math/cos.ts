import type { NodeDefinition } from '../types';

/** cos(x). */
const cos: NodeDefinition = {
  type: 'math/cos',
  title: 'Cosine',
  category: 'math',
  description: 'The cosine of x (radians), component-wise; in [-1, 1].',
  keywords: ['cos', 'trigonometry', 'wave', 'periodic'],
  shader: 'math/cos',
  inputs: {
    x: { default: 0, widget: 'slider', softMin: -3.14159, softMax: 3.14159 },
  },
};
export default cos;
