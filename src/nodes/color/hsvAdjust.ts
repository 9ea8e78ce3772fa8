import type { NodeDefinition } from '../types';

/** Shifts hue and scales saturation and value. */
const hsvAdjust: NodeDefinition = {
  type: 'color/hsv_adjust',
  title: 'Hue/Saturation/Value',
  category: 'color',
  description: 'Shifts the hue (in turns), scales the saturation and scales the value of a colour.',
  keywords: ['hsv', 'hue', 'saturation', 'value', 'adjust', 'tint', 'desaturate'],
  reference: 'Blender Hue/Saturation/Value node',
  shader: 'color/hsv_adjust',
  inputs: {
    color: { default: [0.8, 0.3, 0.2, 1], widget: 'color' },
    hue_shift: {
      default: 0,
      widget: 'slider',
      softMin: -0.5,
      softMax: 0.5,
      description: 'Turns (0.5 = complementary).',
    },
    saturation: { default: 1, widget: 'slider', min: 0, softMax: 2 },
    value: { default: 1, widget: 'slider', min: 0, softMax: 2 },
  },
};
export default hsvAdjust;
