import type { NodeDefinition } from '../types';

/** The 4-vector (x, y, z, w). */
const combine4: NodeDefinition = {
  type: 'vector/combine4',
  title: 'Combine XYZW',
  category: 'vector',
  description: 'Builds a 4-vector (a colour: r, g, b, a) from x, y, z and w.',
  keywords: ['join', 'compose', 'xyzw', 'rgba', 'vec4', 'channels', 'construct'],
  shader: 'vector/combine4',
  inputs: {
    x: { default: 0, widget: 'slider', softMin: 0, softMax: 1 },
    y: { default: 0, widget: 'slider', softMin: 0, softMax: 1 },
    z: { default: 0, widget: 'slider', softMin: 0, softMax: 1 },
    w: { default: 1, widget: 'slider', softMin: 0, softMax: 1 },
  },
};
export default combine4;
