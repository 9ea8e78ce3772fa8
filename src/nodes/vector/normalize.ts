import type { NodeDefinition } from '../types';

/** v / |v|. */
const normalize: NodeDefinition = {
  type: 'vector/normalize',
  title: 'Normalise',
  category: 'vector',
  description: 'The direction of v with length 1; the zero vector stays zero.',
  keywords: ['normalize', 'normalise', 'unit vector', 'direction'],
  shader: 'vector/normalize',
  inputs: {
    v: { default: 1, widget: 'slider', softMin: -1, softMax: 1 },
  },
};
export default normalize;
