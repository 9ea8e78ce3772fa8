import type { NodeDefinition } from '../types';

/** The 3-vector (x, y, z). */
const combine3: NodeDefinition = {
  type: 'vector/combine3',
  title: 'Combine XYZ',
  category: 'vector',
  description: 'Builds a 3-vector from x, y and z.',
  keywords: ['join', 'compose', 'xyz', 'vec3', 'construct'],
  shader: 'vector/combine3',
  inputs: {
    x: { default: 0, widget: 'slider', softMin: -1, softMax: 1 },
    y: { default: 0, widget: 'slider', softMin: -1, softMax: 1 },
    z: { default: 0, widget: 'slider', softMin: -1, softMax: 1 },
  },
};
export default combine3;
