import type { NodeDefinition } from '../types';

/** Adds brightness and scales contrast about 0.5. */
const brightnessContrast: NodeDefinition = {
  type: 'color/brightness_contrast',
  title: 'Brightness/Contrast',
  category: 'color',
  description:
    'Adds brightness and scales contrast about mid-grey: max((1 + contrast) rgb + brightness - contrast / 2, 0).',
  keywords: ['brightness', 'contrast', 'levels', 'exposure', 'adjust'],
  reference: 'Blender Bright/Contrast node',
  shader: 'color/brightness_contrast',
  inputs: {
    color: { default: [0.5, 0.5, 0.5, 1], widget: 'color' },
    brightness: { default: 0, widget: 'slider', softMin: -1, softMax: 1 },
    contrast: { default: 0, widget: 'slider', softMin: -1, softMax: 1 },
  },
};
export default brightnessContrast;
