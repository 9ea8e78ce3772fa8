import type { NodeDefinition } from '../types';

/** smoothstep(edge0, edge1, x). */
const smoothstep: NodeDefinition = {
  type: 'math/smoothstep',
  title: 'Smoothstep',
  category: 'math',
  description: 'A smooth Hermite step from 0 at edge0 to 1 at edge1, component-wise; edge0 > edge1 falls from 1 to 0.',
  keywords: ['smooth step', 'ease', 'hermite', 'soft threshold', 'fade'],
  shader: 'math/smoothstep',
  inputs: {
    edge0: { default: 0, widget: 'slider', softMin: 0, softMax: 1 },
    edge1: { default: 1, widget: 'slider', softMin: 0, softMax: 1 },
    x: { default: 0.5, widget: 'slider', softMin: 0, softMax: 1 },
  },
};
export default smoothstep;
