import type { NodeDefinition } from '../types';

/** p + offset. */
const translate: NodeDefinition = {
  type: 'coord/translate',
  title: 'Translate',
  category: 'coord',
  description: 'Moves the coordinates by an offset (the pattern appears moved the opposite way).',
  keywords: ['move', 'offset', 'shift', 'position', 'mapping'],
  shader: 'coord/translate',
  inputs: {
    p: {
      default: [0, 0, 0],
      widget: 'vector',
      implicit: 'position',
      description: 'The point to evaluate at: connect a Position or UV. Unconnected, it is the texture position.',
    },
    offset: { default: [0, 0, 0], widget: 'vector' },
  },
};
export default translate;
