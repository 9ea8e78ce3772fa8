import type { NodeDefinition } from '../types';

/** The surface parameterisation and its components. */
const uv: NodeDefinition = {
  type: 'input/uv',
  title: 'UV',
  category: 'input',
  description: 'The surface parameterisation of the shaded point, u and v in [0, 1].',
  keywords: ['texture coordinates', 'texcoord', 'st', 'surface', 'parameterisation', 'parametrization'],
  shader: 'input/uv',
};
export default uv;
