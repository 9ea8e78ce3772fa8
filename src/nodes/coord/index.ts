import type { NodeDefinition } from '../types';
import translate from './translate';
import rotate from './rotate';
import rotateEuler from './rotateEuler';
import scale from './scale';
import twist from './twist';
import domainWarp from './domainWarp';

/** Coordinate nodes, in palette order. */
export const coordNodes: readonly NodeDefinition[] = [translate, rotate, rotateEuler, scale, twist, domainWarp];
