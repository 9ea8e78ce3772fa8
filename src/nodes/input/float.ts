import type { NodeDefinition } from '../types';

/** A number set on the node. */
const float: NodeDefinition = {
  type: 'input/float',
  title: 'Number',
  category: 'input',
  description: 'A constant number set on the node.',
  keywords: ['constant', 'value', 'scalar', 'float', 'parameter', 'slider'],
  shader: 'input/float',
  inputs: {
    value: { default: 0.5, widget: 'number', softMin: 0, softMax: 1, paramOnly: true },
  },
};
export default float;
