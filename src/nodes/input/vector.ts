import type { NodeDefinition } from '../types';

/** A 3-vector set on the node. */
const vector: NodeDefinition = {
  type: 'input/vector',
  title: 'Vector',
  category: 'input',
  description: 'A constant 3-component vector set on the node.',
  keywords: ['constant', 'vec3', 'xyz', 'direction', 'offset', 'parameter'],
  shader: 'input/vector',
  inputs: {
    value: { default: [0, 0, 0], widget: 'vector', paramOnly: true },
  },
};
export default vector;
