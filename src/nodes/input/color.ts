import type { NodeDefinition } from '../types';

/** A colour set on the node. */
const color: NodeDefinition = {
  type: 'input/color',
  title: 'Colour',
  category: 'input',
  description: 'A constant linear RGBA colour set with a colour picker.',
  keywords: ['constant', 'rgb', 'rgba', 'color', 'swatch', 'picker', 'parameter'],
  shader: 'input/color',
  inputs: {
    color: { default: [0.8, 0.8, 0.8, 1], widget: 'color', min: 0, max: 1, paramOnly: true },
  },
};
export default color;
