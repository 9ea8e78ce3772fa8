import type { NodeDefinition } from '../types';

/** 1 / sqrt(x), safe for x <= 0. */
const inversesqrt: NodeDefinition = {
  type: 'math/inversesqrt',
  title: 'Inverse Square Root',
  category: 'math',
  description: '1 / sqrt(x), component-wise; x <= 0 gives 0.',
  keywords: ['inversesqrt', 'rsqrt', 'reciprocal square root'],
  shader: 'math/inversesqrt',
  inputs: {
    x: { default: 1, widget: 'slider', softMin: 0, softMax: 4 },
  },
};
export default inversesqrt;
