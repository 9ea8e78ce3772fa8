import type { NodeDefinition } from '../types';

/** max(a, b). */
const max: NodeDefinition = {
  type: 'math/max',
  title: 'Maximum',
  category: 'math',
  description: 'The larger of a and b, component-wise.',
  keywords: ['max', 'larger', 'highest', 'lighten'],
  shader: 'math/max',
  inputs: {
    a: { default: 0, widget: 'slider', softMin: -1, softMax: 1 },
    b: { default: 0, widget: 'slider', softMin: -1, softMax: 1 },
  },
};
export default max;
