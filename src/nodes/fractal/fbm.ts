import type { NodeDefinition } from '../types';
import { basisSetting } from './basisSetting';
import { octaveInputs } from './octaveInputs';

/** Fractional Brownian motion over a chosen basis noise. */
const fbm: NodeDefinition = {
  type: 'fractal/fbm',
  title: 'Fractal Sum (fBm)',
  category: 'fractal',
  description:
    'Sum of octaves of noise, each lacunarity times finer and gain times weaker: clouds, terrain, natural detail. Range about [-2, 2] for gain 0.5 (the basis range times (1 - gain^octaves) / (1 - gain)).',
  keywords: [
    'fbm',
    'fractional brownian motion',
    'fractal',
    'octaves',
    'fractal sum',
    '1/f',
    'clouds',
    'terrain',
    'musgrave',
  ],
  reference: 'F. K. Musgrave, fBm, in Ebert et al., Texturing and Modeling: A Procedural Approach',
  shader: 'fractal/fbm',
  // signed but for the cellular bases, whose distances are >= 0
  previewRange: (settings) => ((settings.basis ?? basisSetting.default).startsWith('cellular') ? undefined : [-1, 1]),
  inputs: {
    ...octaveInputs,
    gain: {
      default: 0.5,
      min: 0,
      softMax: 1,
      widget: 'slider',
      description: 'Amplitude ratio between successive octaves (lacunarity^-H).',
    },
  },
  settings: [basisSetting],
};
export default fbm;
