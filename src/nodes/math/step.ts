import type { NodeDefinition } from '../types';

/** step(edge, x). */
const step: NodeDefinition = {
  type: 'math/step',
  title: 'Step',
  category: 'math',
  description: '0 where x < edge and 1 where x >= edge, component-wise: a hard threshold.',
  keywords: ['threshold', 'heaviside', 'cutoff', 'mask', 'binary'],
  shader: 'math/step',
  inputs: {
    edge: { default: 0.5, widget: 'slider', softMin: 0, softMax: 1 },
    x: { default: 0, widget: 'slider', softMin: 0, softMax: 1 },
  },
};
export default step;
