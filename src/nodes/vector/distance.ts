import type { NodeDefinition } from '../types';

/** |a - b|. */
const distance: NodeDefinition = {
  type: 'vector/distance',
  title: 'Distance',
  category: 'vector',
  description: 'The Euclidean distance between two points, in [0, inf).',
  keywords: ['length', 'euclidean', 'radius', 'sphere', 'circle'],
  shader: 'vector/distance',
  inputs: {
    a: { default: 0, widget: 'slider', softMin: -1, softMax: 1 },
    b: { default: 0, widget: 'slider', softMin: -1, softMax: 1 },
  },
};
export default distance;
