import type { NodeDefinition } from '../types';

/** a x b. */
const cross: NodeDefinition = {
  type: 'vector/cross',
  title: 'Cross Product',
  category: 'vector',
  description: 'The cross product a x b: perpendicular to both, right-handed.',
  keywords: ['cross', 'vector product', 'perpendicular', 'normal'],
  shader: 'vector/cross',
  inputs: {
    a: { default: [1, 0, 0], widget: 'vector' },
    b: { default: [0, 1, 0], widget: 'vector' },
  },
};
export default cross;
