/** Valid parameter values for a port type and its InputSpec, read from a choice sequence. */
import type { ParamValue, PortType, RampValue } from '../../../src/graph/types';
import type { InputSpec } from '../../../src/nodes/types';
import type { Choices } from './choices';

const SIZE: Readonly<Record<string, number>> = { vec2: 2, vec3: 3, vec4: 4 };

/** A number within the spec's limits (soft range mostly, hard limits and large values sometimes). */
function number(ch: Choices, spec: InputSpec): number {
  const lo = spec.min ?? spec.softMin ?? -10;
  const hi = spec.max ?? spec.softMax ?? 10;
  const mode = ch.int(10);
  if (mode === 0 && spec.min === undefined) return -1e6 * ch.unit();
  if (mode === 1 && spec.max === undefined) return 1e6 * ch.unit();
  const softLo = Math.max(lo, spec.softMin ?? lo);
  const softHi = Math.min(hi, spec.softMax ?? hi);
  return ch.between(softLo, softHi);
}

/** A colour ramp of 1 to 16 stops, positions in any order. */
export function rampValue(ch: Choices): RampValue {
  const count = 1 + ch.int(16);
  const stops = Array.from({ length: count }, () => ({
    pos: ch.unit(),
    color: [ch.unit(), ch.unit(), ch.unit(), ch.unit()] as [number, number, number, number],
  }));
  return { interpolation: ch.pick(['linear', 'constant', 'smooth'] as const), stops };
}

/** A value for an input of `type` (a port type, 'ramp', 'float[16]' or 'vec4[16]'). */
export function paramValue(
  ch: Choices,
  type: PortType | 'ramp' | 'float[16]' | 'vec4[16]',
  spec: InputSpec = {},
): ParamValue {
  if (spec.options && spec.options.length) return ch.pick(spec.options).value;
  switch (type) {
    case 'ramp':
      return rampValue(ch);
    case 'float[16]':
      return Array.from({ length: 16 }, () => number(ch, spec));
    case 'vec4[16]':
      return Array.from({ length: 64 }, () => ch.unit());
    case 'bool':
      return ch.chance(0.5);
    case 'int':
      return Math.round(ch.between(spec.min ?? -20, spec.max ?? 20));
    case 'float':
      return number(ch, spec);
    default:
      return Array.from({ length: SIZE[type] }, () => number(ch, spec));
  }
}
