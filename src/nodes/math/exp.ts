import type { NodeDefinition } from '../types';

/** e^x. */
const exp: NodeDefinition = {
  type: 'math/exp',
  title: 'Exponential',
  category: 'math',
  description: 'e to the power x, component-wise.',
  keywords: ['exp', 'e^x', 'growth'],
  shader: 'math/exp',
  inputs: {
    x: { default: 0, widget: 'slider', softMin: -1, softMax: 1 },
  },
};
export default exp;
