import type { NodeDefinition } from '../types';

/** The components of a 3-vector. */
const split3: NodeDefinition = {
  type: 'vector/split3',
  title: 'Split XYZ',
  category: 'vector',
  description: 'Splits a 3-vector into its x, y and z components.',
  keywords: ['separate', 'components', 'xyz', 'swizzle', 'decompose'],
  shader: 'vector/split3',
  inputs: {
    v: { default: [0, 0, 0], widget: 'vector' },
  },
};
export default split3;
