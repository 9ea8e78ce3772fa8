import type { NodeDefinition } from '../types';

/** |x|. */
const abs: NodeDefinition = {
  type: 'math/abs',
  title: 'Absolute',
  category: 'math',
  description: 'The absolute value |x|, component-wise (folds negative values up; turbulence uses it).',
  keywords: ['abs', 'magnitude', 'fold', 'positive'],
  shader: 'math/abs',
  inputs: {
    x: { default: 0, widget: 'slider', softMin: -1, softMax: 1 },
  },
};
export default abs;
