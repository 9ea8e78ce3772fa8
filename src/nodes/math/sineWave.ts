import type { NodeDefinition } from '../types';

/** amplitude sin(2 pi (frequency x + phase)). */
const sineWave: NodeDefinition = {
  type: 'math/sine_wave',
  title: 'Sine Wave',
  category: 'math',
  description:
    'A sine wave of x with a frequency (cycles per unit), a phase (in cycles) and an amplitude; in [-amplitude, amplitude].',
  keywords: ['sin', 'oscillator', 'periodic', 'frequency', 'phase', 'stripes', 'marble'],
  shader: 'math/sine_wave',
  inputs: {
    x: { default: 0, widget: 'slider', softMin: -1, softMax: 1 },
    frequency: { default: 1, widget: 'slider', softMin: 0, softMax: 10 },
    phase: { default: 0, widget: 'slider', softMin: 0, softMax: 1 },
    amplitude: { default: 1, widget: 'slider', softMin: 0, softMax: 2 },
  },
};
export default sineWave;
