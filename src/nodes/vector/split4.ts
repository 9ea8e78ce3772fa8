import type { NodeDefinition } from '../types';

/** The components of a 4-vector. */
const split4: NodeDefinition = {
  type: 'vector/split4',
  title: 'Split XYZW',
  category: 'vector',
  description: 'Splits a 4-vector (a colour: r, g, b, a) into its x, y, z and w components.',
  keywords: ['separate', 'components', 'xyzw', 'rgba', 'channels', 'alpha', 'decompose'],
  shader: 'vector/split4',
  inputs: {
    v: { default: [0, 0, 0, 1], widget: 'vector' },
  },
};
export default split4;
