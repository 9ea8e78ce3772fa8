import type { NodeDefinition } from '../types';

/** A linear ramp from start to end. */
const linearGradient: NodeDefinition = {
  type: 'pattern/linear_gradient',
  title: 'Linear Gradient',
  category: 'pattern',
  description: 'A linear ramp from 0 at start to 1 at end, clamped outside.',
  keywords: ['gradient', 'ramp', 'linear', 'fade', 'blend'],
  shader: 'pattern/linear_gradient',
  inputs: {
    p: {
      default: [0, 0, 0],
      widget: 'vector',
      implicit: 'position',
      description: 'The point to evaluate at: connect a Position or UV. Unconnected, it is the texture position.',
    },
    start: { default: [-1, 0, 0], widget: 'vector' },
    end: { default: [1, 0, 0], widget: 'vector' },
  },
};
export default linearGradient;
