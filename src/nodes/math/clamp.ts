import type { NodeDefinition } from '../types';

/** clamp(x, low, high). */
const clamp: NodeDefinition = {
  type: 'math/clamp',
  title: 'Clamp',
  category: 'math',
  description: 'Limits x to [low, high], component-wise.',
  keywords: ['limit', 'saturate', 'range', 'bound'],
  shader: 'math/clamp',
  inputs: {
    x: { default: 0, widget: 'slider', softMin: -1, softMax: 1 },
    low: { default: 0, widget: 'slider', softMin: 0, softMax: 1 },
    high: { default: 1, widget: 'slider', softMin: 0, softMax: 1 },
  },
};
export default clamp;
