import type { NodeDefinition } from '../types';

/** fract(x). */
const fract: NodeDefinition = {
  type: 'math/fract',
  title: 'Fraction',
  category: 'math',
  description: 'The fractional part x - floor(x) in [0, 1): a sawtooth of period 1, component-wise.',
  keywords: ['fract', 'fractional', 'sawtooth', 'repeat', 'wrap'],
  shader: 'math/fract',
  inputs: {
    x: { default: 0, widget: 'slider', softMin: -2, softMax: 2 },
  },
};
export default fract;
