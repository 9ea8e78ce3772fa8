import type { NodeDefinition } from '../types';

/** Blends two colours with a blend mode. */
const mix: NodeDefinition = {
  type: 'color/mix',
  title: 'Mix Colours',
  category: 'color',
  description:
    'Blends colour b over colour a by a factor with a blend mode: mix, multiply, screen, overlay, add, subtract, difference, darken or lighten.',
  keywords: ['mix colors', 'blend', 'blend mode', 'multiply', 'screen', 'overlay', 'add', 'composite', 'layer'],
  reference: 'W3C Compositing and Blending Level 1 (blend mode formulas)',
  shader: 'color/mix',
  inputs: {
    a: { default: [0, 0, 0, 1], widget: 'color' },
    b: { default: [1, 1, 1, 1], widget: 'color' },
    factor: { default: 0.5, widget: 'slider', min: 0, max: 1 },
    mode: {
      default: 0,
      widget: 'enum',
      paramOnly: true,
      options: [
        { value: 0, label: 'Mix' },
        { value: 1, label: 'Multiply' },
        { value: 2, label: 'Screen' },
        { value: 3, label: 'Overlay' },
        { value: 4, label: 'Add' },
        { value: 5, label: 'Subtract' },
        { value: 6, label: 'Difference' },
        { value: 7, label: 'Darken' },
        { value: 8, label: 'Lighten' },
      ],
    },
  },
};
export default mix;
