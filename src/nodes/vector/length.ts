import type { NodeDefinition } from '../types';

/** |v|. */
const length: NodeDefinition = {
  type: 'vector/length',
  title: 'Length',
  category: 'vector',
  description: 'The Euclidean length of a vector, in [0, inf).',
  keywords: ['magnitude', 'norm', 'size', 'radius'],
  shader: 'vector/length',
  inputs: {
    v: { default: 0, widget: 'slider', softMin: -1, softMax: 1 },
  },
};
export default length;
