import type { NodeDefinition } from '../types';

/** A transfer function from a value to a colour. */
const ramp: NodeDefinition = {
  type: 'color/ramp',
  title: 'Colour Ramp',
  category: 'color',
  description:
    'Maps a value to a colour through up to 16 stops, interpolated linearly, constantly or smoothly (a transfer function).',
  keywords: ['color ramp', 'gradient', 'transfer function', 'lookup', 'palette', 'map', 'lut', 'colorize'],
  shader: 'color/ramp',
  inputs: {
    t: { default: 0.5, widget: 'slider', softMin: 0, softMax: 1 },
    ramp: {
      widget: 'ramp',
      paramOnly: true,
      default: {
        interpolation: 'linear',
        stops: [
          { pos: 0, color: [0, 0, 0, 1] },
          { pos: 1, color: [1, 1, 1, 1] },
        ],
      },
    },
  },
};
export default ramp;
