import type { NodeDefinition } from '../types';

/** acos(x), x clamped to [-1, 1]. */
const acos: NodeDefinition = {
  type: 'math/acos',
  title: 'Arccosine',
  category: 'math',
  description: 'The inverse cosine in radians, in [0, pi]; x is clamped to [-1, 1] first.',
  keywords: ['acos', 'inverse cosine', 'trigonometry'],
  shader: 'math/acos',
  inputs: {
    x: { default: 0, widget: 'slider', softMin: -1, softMax: 1 },
  },
};
export default acos;
