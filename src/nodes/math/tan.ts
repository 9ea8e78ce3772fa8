import type { NodeDefinition } from '../types';

/** tan(x). */
const tan: NodeDefinition = {
  type: 'math/tan',
  title: 'Tangent',
  category: 'math',
  description: 'The tangent of x (radians), component-wise.',
  keywords: ['tan', 'trigonometry'],
  shader: 'math/tan',
  inputs: {
    x: { default: 0, widget: 'slider', softMin: -1.5, softMax: 1.5 },
  },
};
export default tan;
