import type { NodeDefinition } from '../types';

/** asin(x), x clamped to [-1, 1]. */
const asin: NodeDefinition = {
  type: 'math/asin',
  title: 'Arcsine',
  category: 'math',
  description: 'The inverse sine in radians, in [-pi/2, pi/2]; x is clamped to [-1, 1] first.',
  keywords: ['asin', 'inverse sine', 'trigonometry'],
  shader: 'math/asin',
  inputs: {
    x: { default: 0, widget: 'slider', softMin: -1, softMax: 1 },
  },
};
export default asin;
