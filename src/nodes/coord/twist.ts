import type { NodeDefinition } from '../types';

/** p rotated about an axis by an angle proportional to the distance along it. */
const twist: NodeDefinition = {
  type: 'coord/twist',
  title: 'Twist',
  category: 'coord',
  description:
    'Rotates the coordinates about an axis by `rate` degrees per unit along it, turning straight features into helices.',
  keywords: ['spiral', 'helix', 'swirl', 'torsion', 'deform'],
  shader: 'coord/twist',
  inputs: {
    p: {
      default: [0, 0, 0],
      widget: 'vector',
      implicit: 'position',
      description: 'The point to evaluate at: connect a Position or UV. Unconnected, it is the texture position.',
    },
    axis: { default: [0, 0, 1], widget: 'vector' },
    rate: {
      default: 90,
      widget: 'slider',
      softMin: -360,
      softMax: 360,
      description: 'Degrees per unit along the axis.',
    },
    center: { default: [0, 0, 0], widget: 'vector', description: 'The point that stays in place.' },
  },
};
export default twist;
