import type { NodeDefinition } from '../types';

/** ceil(x). */
const ceil: NodeDefinition = {
  type: 'math/ceil',
  title: 'Ceiling',
  category: 'math',
  description: 'Rounds x up to an integer, component-wise.',
  keywords: ['ceil', 'round up', 'integer'],
  shader: 'math/ceil',
  inputs: {
    x: { default: 0, widget: 'slider', softMin: -2, softMax: 2 },
  },
};
export default ceil;
