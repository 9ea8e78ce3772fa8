import type { NodeDefinition } from '../types';

/** The unit surface normal. */
const normal: NodeDefinition = {
  type: 'input/normal',
  title: 'Normal',
  category: 'input',
  description: 'The unit surface normal at the shaded point; each component in [-1, 1].',
  keywords: ['surface', 'orientation', 'n', 'facing'],
  shader: 'input/normal',
};
export default normal;
