import type { NodeDefinition } from '../types';

/** mix(a, b, t). */
const mix: NodeDefinition = {
  type: 'math/mix',
  title: 'Mix',
  category: 'math',
  description: 'Linear interpolation from a (t = 0) to b (t = 1), component-wise.',
  keywords: ['lerp', 'interpolate', 'blend', 'linear interpolation', 'mix'],
  shader: 'math/mix',
  inputs: {
    a: { default: 0, widget: 'slider', softMin: 0, softMax: 1 },
    b: { default: 1, widget: 'slider', softMin: 0, softMax: 1 },
    t: { default: 0.5, widget: 'slider', softMin: 0, softMax: 1 },
  },
};
export default mix;
