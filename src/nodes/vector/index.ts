import type { NodeDefinition } from '../types';
import dot from './dot';
import length from './length';
import distance from './distance';
import normalize from './normalize';
import cross from './cross';
import split3 from './split3';
import combine3 from './combine3';
import split4 from './split4';
import combine4 from './combine4';

/** Vector nodes, in palette order. */
export const vectorNodes: readonly NodeDefinition[] = [
  dot,
  length,
  distance,
  normalize,
  cross,
  split3,
  combine3,
  split4,
  combine4,
];
