import type { NodeDefinition } from '../types';

/** atan2(y, x). */
const atan2: NodeDefinition = {
  type: 'math/atan2',
  title: 'Arctangent2',
  category: 'math',
  description: 'The angle of the point (x, y) in radians, in [-pi, pi]; (0, 0) gives 0.',
  keywords: ['atan', 'atan2', 'angle', 'polar', 'inverse tangent', 'trigonometry'],
  shader: 'math/atan2',
  inputs: {
    y: { default: 0, widget: 'slider', softMin: -1, softMax: 1 },
    x: { default: 1, widget: 'slider', softMin: -1, softMax: 1 },
  },
};
export default atan2;
