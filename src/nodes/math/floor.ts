import type { NodeDefinition } from '../types';

/** floor(x). */
const floor: NodeDefinition = {
  type: 'math/floor',
  title: 'Floor',
  category: 'math',
  description: 'Rounds x down to an integer, component-wise (makes steps and cells).',
  keywords: ['round down', 'integer', 'quantise', 'quantize', 'steps'],
  shader: 'math/floor',
  inputs: {
    x: { default: 0, widget: 'slider', softMin: -2, softMax: 2 },
  },
};
export default floor;
