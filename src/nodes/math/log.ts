import type { NodeDefinition } from '../types';

/** ln(x), safe for x <= 0. */
const log: NodeDefinition = {
  type: 'math/log',
  title: 'Logarithm',
  category: 'math',
  description: 'The natural logarithm of x, component-wise; x <= 0 gives 0.',
  keywords: ['log', 'ln', 'natural logarithm'],
  shader: 'math/log',
  inputs: {
    x: { default: 1, widget: 'slider', softMin: 0, softMax: 10 },
  },
};
export default log;
