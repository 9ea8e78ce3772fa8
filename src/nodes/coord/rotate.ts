import type { NodeDefinition } from '../types';

/** p rotated about an axis by an angle in degrees. */
const rotate: NodeDefinition = {
  type: 'coord/rotate',
  title: 'Rotate',
  category: 'coord',
  description:
    "Rotates the coordinates about an axis through a center by an angle in degrees (right-hand rule; Rodrigues' formula).",
  keywords: ['rotation', 'axis angle', 'turn', 'spin', 'orient', 'mapping'],
  reference: "Rodrigues' rotation formula",
  shader: 'coord/rotate',
  inputs: {
    p: {
      default: [0, 0, 0],
      widget: 'vector',
      implicit: 'position',
      description: 'The point to evaluate at: connect a Position or UV. Unconnected, it is the texture position.',
    },
    axis: { default: [0, 0, 1], widget: 'vector' },
    angle: { default: 0, widget: 'slider', softMin: -180, softMax: 180, description: 'Degrees.' },
    center: { default: [0, 0, 0], widget: 'vector', description: 'The point that stays in place.' },
  },
};
export default rotate;
