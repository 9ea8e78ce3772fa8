import type { NodeDefinition } from '../types';
import position from './position';
import uv from './uv';
import normal from './normal';
import time from './time';
import float from './float';
import vector from './vector';
import color from './color';

/** Input nodes, in palette order. */
export const inputNodes: readonly NodeDefinition[] = [position, uv, normal, time, float, vector, color];
