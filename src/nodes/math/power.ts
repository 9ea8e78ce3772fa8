import type { NodeDefinition } from '../types';

/** base^exponent, defined for every input. */
const power: NodeDefinition = {
  type: 'math/power',
  title: 'Power',
  category: 'math',
  description:
    'base to the power exponent, component-wise. A negative base with an integer exponent keeps its sign ((-2)^3 = -8); with a fractional exponent it gives 0; 0^0 = 1 and 0 to a negative power gives 0.',
  keywords: ['pow', 'exponent', 'square', 'cube', 'gamma', '^'],
  reference: 'Blender Math node, safe power',
  shader: 'math/power',
  inputs: {
    base: { default: 1, widget: 'slider', softMin: 0, softMax: 2 },
    exponent: { default: 2, widget: 'slider', softMin: 0, softMax: 4 },
  },
};
export default power;
