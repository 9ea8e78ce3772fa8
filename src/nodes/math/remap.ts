import type { NodeDefinition } from '../types';

/** x mapped from one range to another, optionally clamped. */
const remap: NodeDefinition = {
  type: 'math/remap',
  title: 'Remap',
  category: 'math',
  description:
    'Maps x linearly from the range [from min, from max] to [to min, to max], component-wise, optionally clamped to the target range.',
  keywords: ['map range', 'rescale', 'normalise', 'normalize', 'fit', 'linear map'],
  shader: 'math/remap',
  inputs: {
    x: { default: 0.5, widget: 'slider', softMin: 0, softMax: 1 },
    from_min: { default: 0, widget: 'slider', softMin: -1, softMax: 1 },
    from_max: { default: 1, widget: 'slider', softMin: -1, softMax: 1 },
    to_min: { default: 0, widget: 'slider', softMin: 0, softMax: 1 },
    to_max: { default: 1, widget: 'slider', softMin: 0, softMax: 1 },
    clamped: { default: true, widget: 'toggle', paramOnly: true, description: 'Clamp the result to the target range.' },
  },
};
export default remap;
