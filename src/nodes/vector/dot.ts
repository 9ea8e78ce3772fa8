import type { NodeDefinition } from '../types';

/** a . b. */
const dot: NodeDefinition = {
  type: 'vector/dot',
  title: 'Dot Product',
  category: 'vector',
  description:
    'The dot product of a and b: the cosine of the angle between unit vectors, a projection, a facing ratio.',
  keywords: ['dot', 'scalar product', 'projection', 'cosine', 'facing'],
  shader: 'vector/dot',
  inputs: {
    a: { default: 0, widget: 'slider', softMin: -1, softMax: 1 },
    b: { default: 0, widget: 'slider', softMin: -1, softMax: 1 },
  },
};
export default dot;
