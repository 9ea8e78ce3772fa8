import type { NodeDefinition } from '../types';

/** min(a, b). */
const min: NodeDefinition = {
  type: 'math/min',
  title: 'Minimum',
  category: 'math',
  description: 'The smaller of a and b, component-wise.',
  keywords: ['min', 'smaller', 'lowest', 'darken'],
  shader: 'math/min',
  inputs: {
    a: { default: 0, widget: 'slider', softMin: -1, softMax: 1 },
    b: { default: 0, widget: 'slider', softMin: -1, softMax: 1 },
  },
};
export default min;
