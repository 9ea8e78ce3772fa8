import type { NodeDefinition } from '../types';

/** The shaded point's texture-space position and its components. */
const position: NodeDefinition = {
  type: 'input/position',
  title: 'Position',
  category: 'input',
  description:
    'The texture-space position of the shaded point (solid textures are functions of it), and its x, y and z.',
  keywords: ['coordinates', 'point', 'p', 'xyz', 'object', 'generated', 'location'],
  shader: 'input/position',
};
export default position;
