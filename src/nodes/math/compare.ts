import type { NodeDefinition } from '../types';

/** a < b, a > b, a = b within epsilon, or a != b, as 0/1. */
const compare: NodeDefinition = {
  type: 'math/compare',
  title: 'Compare',
  category: 'math',
  description:
    '1 where the comparison of a and b holds and 0 where it does not, component-wise: less than, greater than, equal within epsilon or not equal.',
  keywords: ['less than', 'greater than', 'equal', 'not equal', 'comparison', 'condition', 'if', '<', '>', '=='],
  shader: 'math/compare',
  inputs: {
    a: { default: 0, widget: 'slider', softMin: -1, softMax: 1 },
    b: { default: 0, widget: 'slider', softMin: -1, softMax: 1 },
    mode: {
      default: 0,
      widget: 'enum',
      paramOnly: true,
      options: [
        { value: 0, label: 'Less than' },
        { value: 1, label: 'Greater than' },
        { value: 2, label: 'Equal' },
        { value: 3, label: 'Not equal' },
      ],
    },
    epsilon: {
      default: 0.001,
      widget: 'number',
      min: 0,
      softMax: 0.1,
      description: 'Tolerance of Equal and Not equal.',
    },
  },
};
export default compare;
