import type { NodeDefinition } from '../types';
import ramp from './ramp';
import mix from './mix';
import hsvAdjust from './hsvAdjust';
import brightnessContrast from './brightnessContrast';
import invert from './invert';
import rgbToHsv from './rgbToHsv';
import hsvToRgb from './hsvToRgb';

/** Colour nodes, in palette order. */
export const colorNodes: readonly NodeDefinition[] = [
  ramp,
  mix,
  hsvAdjust,
  brightnessContrast,
  invert,
  rgbToHsv,
  hsvToRgb,
];
