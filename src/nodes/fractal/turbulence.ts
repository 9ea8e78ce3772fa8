import type { NodeDefinition } from '../types';
import { basisSetting } from './basisSetting';
import { octaveInputs } from './octaveInputs';

/** Perlin's turbulence: a fractal sum of |noise|. */
const turbulence: NodeDefinition = {
  type: 'fractal/turbulence',
  title: 'Turbulence',
  category: 'fractal',
  description:
    'Sum of octaves of |noise|, creased where the noise crosses zero: marble veins, fire, billowing clouds. Range [0, about 1.2] for gain 0.5 and Perlin noise.',
  keywords: ['turbulence', 'fractal', 'octaves', 'abs', 'marble', 'fire', 'billow', 'perlin'],
  reference: 'K. Perlin, "An Image Synthesizer", SIGGRAPH 1985',
  shader: 'fractal/turbulence',
  inputs: {
    ...octaveInputs,
    gain: {
      default: 0.5,
      min: 0,
      softMax: 1,
      widget: 'slider',
      description: 'Amplitude ratio between successive octaves.',
    },
  },
  settings: [basisSetting],
};
export default turbulence;
