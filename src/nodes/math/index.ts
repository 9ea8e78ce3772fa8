import type { NodeDefinition } from '../types';
import add from './add';
import subtract from './subtract';
import multiply from './multiply';
import divide from './divide';
import modulo from './modulo';
import min from './min';
import max from './max';
import abs from './abs';
import sign from './sign';
import floor from './floor';
import ceil from './ceil';
import fract from './fract';
import negate from './negate';
import oneMinus from './oneMinus';
import sin from './sin';
import cos from './cos';
import tan from './tan';
import asin from './asin';
import acos from './acos';
import atan2 from './atan2';
import sineWave from './sineWave';
import exp from './exp';
import log from './log';
import sqrt from './sqrt';
import inversesqrt from './inversesqrt';
import power from './power';
import step from './step';
import compare from './compare';
import mix from './mix';
import clamp from './clamp';
import smoothstep from './smoothstep';
import remap from './remap';

/** Maths nodes, in palette order. */
export const mathNodes: readonly NodeDefinition[] = [
  add,
  subtract,
  multiply,
  divide,
  modulo,
  min,
  max,
  abs,
  sign,
  floor,
  ceil,
  fract,
  negate,
  oneMinus,
  sin,
  cos,
  tan,
  asin,
  acos,
  atan2,
  sineWave,
  exp,
  log,
  sqrt,
  inversesqrt,
  power,
  step,
  compare,
  mix,
  clamp,
  smoothstep,
  remap,
];
