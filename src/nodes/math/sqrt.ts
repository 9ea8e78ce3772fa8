import type { NodeDefinition } from '../types';

/** sqrt(x), safe for x < 0. */
const sqrt: NodeDefinition = {
  type: 'math/sqrt',
  title: 'Square Root',
  category: 'math',
  description: 'The square root of x, component-wise; x < 0 gives 0.',
  keywords: ['sqrt', 'root'],
  shader: 'math/sqrt',
  inputs: {
    x: { default: 1, widget: 'slider', softMin: 0, softMax: 4 },
  },
};
export default sqrt;
