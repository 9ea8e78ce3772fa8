import type { NodeDefinition } from '../types';
import { basisSetting } from './basisSetting';
import { octaveInputs } from './octaveInputs';

/** Musgrave's ridged multifractal. */
const ridged: NodeDefinition = {
  type: 'fractal/ridged',
  title: 'Ridged Multifractal',
  category: 'fractal',
  description:
    'Octaves of (offset - |noise|)^2, each weighted by the one before, so sharp ridges gather detail: mountain ranges, veins. Range [0, about 2] for the defaults.',
  keywords: ['ridged', 'multifractal', 'musgrave', 'mountains', 'ridges', 'terrain', 'fractal', 'octaves'],
  reference:
    'F. K. Musgrave, RidgedMultifractal, in Ebert et al., Texturing and Modeling: A Procedural Approach, ch. 16',
  shader: 'fractal/ridged',
  // about [0, 2] for the defaults: shown whole rather than white above 1
  previewRange: [0, 2],
  inputs: {
    ...octaveInputs,
    H: {
      default: 1,
      min: 0,
      softMax: 2,
      widget: 'slider',
      description: 'Fractal increment: octave i has amplitude lacunarity^(-H i).',
    },
    offset: { default: 1, softMin: 0, softMax: 2, widget: 'slider', description: 'Raises the ridges; about 1.' },
    gain: {
      default: 2,
      min: 0,
      softMax: 4,
      widget: 'slider',
      description: "How strongly each octave's signal weights the next.",
    },
  },
  settings: [basisSetting],
};
export default ridged;
