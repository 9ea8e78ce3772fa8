import type { InputSpec } from '../types';

/** Inputs every fractal sum shares (the point, the 4th coordinate, octave count and scale, period, filtering). */
export const octaveInputs: Readonly<Record<string, InputSpec>> = {
  p: {
    default: [0, 0, 0],
    widget: 'vector',
    implicit: 'position',
    description:
      'The point to evaluate at: connect a Position (scaled for smaller features). Unconnected, it is the texture position.',
  },
  w: {
    default: 0,
    widget: 'slider',
    softMin: 0,
    softMax: 10,
    description: 'Fourth coordinate, used by the 4D bases: connect Time to animate.',
  },
  octaves: {
    default: 6,
    min: 0,
    max: 16,
    step: 0.1,
    widget: 'slider',
    description: 'Number of octaves (at most 16); a fraction blends the last one in.',
  },
  lacunarity: {
    default: 2,
    min: 1,
    softMax: 4,
    widget: 'slider',
    description: 'Frequency ratio between successive octaves.',
  },
  period: {
    default: [4, 4, 4],
    min: 1,
    max: 65536,
    step: 1,
    widget: 'vector',
    description:
      'Repeat length of the first octave, used by the tileable basis (keep lacunarity a whole number to tile).',
  },
  filtered: {
    default: true,
    widget: 'toggle',
    description:
      'Average each octave over the pixel (a few samples where it varies across it) and keep of it what a box filter over the pixel keeps, so minified noise looks like a supersampled render instead of aliasing.',
  },
};
