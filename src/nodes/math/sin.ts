import type { NodeDefinition } from '../types';

/** sin(x). */
const sin: NodeDefinition = {
  type: 'math/sin',
  title: 'Sine',
  category: 'math',
  description: 'The sine of x (radians), component-wise; in [-1, 1].',
  keywords: ['sin', 'trigonometry', 'wave', 'periodic'],
  shader: 'math/sin',
  inputs: {
    x: { default: 0, widget: 'slider', softMin: -3.14159, softMax: 3.14159 },
  },
};
export default sin;
