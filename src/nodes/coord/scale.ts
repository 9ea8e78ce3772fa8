import type { NodeDefinition } from '../types';

/** p scaled per axis and uniformly about a center. */
const scale: NodeDefinition = {
  type: 'coord/scale',
  title: 'Scale',
  category: 'coord',
  description:
    'Scales the coordinates about a center per axis and uniformly; larger factors repeat the pattern more often.',
  keywords: ['size', 'zoom', 'stretch', 'frequency', 'mapping', 'resize'],
  shader: 'coord/scale',
  inputs: {
    p: {
      default: [0, 0, 0],
      widget: 'vector',
      implicit: 'position',
      description: 'The point to evaluate at: connect a Position or UV. Unconnected, it is the texture position.',
    },
    factor: { default: [1, 1, 1], widget: 'vector' },
    uniform_factor: { default: 1, widget: 'slider', softMin: 0, softMax: 10 },
    center: { default: [0, 0, 0], widget: 'vector', description: 'The point that stays in place.' },
  },
};
export default scale;
