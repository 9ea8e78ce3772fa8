import type { NodeDefinition } from '../types';

/** sign(x). */
const sign: NodeDefinition = {
  type: 'math/sign',
  title: 'Sign',
  category: 'math',
  description: 'The sign of x: -1, 0 or 1, component-wise.',
  keywords: ['signum', 'polarity'],
  shader: 'math/sign',
  inputs: {
    x: { default: 0, widget: 'slider', softMin: -1, softMax: 1 },
  },
};
export default sign;
