/** Checks a stored parameter value against the declared type of the input it sets. */
import * as v from 'valibot';
import type { ParamValue } from './types';
import { RampValueSchema } from './schema';
import { describeValue } from './describeValue';

const VECTOR_SIZE: Readonly<Record<string, number>> = { vec2: 2, vec3: 3, vec4: 4 };

/** Why `value` cannot set an input of declared type `type` (a message fragment), or null when it fits or the type is not one we know. */
export function checkParamValue(value: ParamValue, type: string): string | null {
  const got = describeValue(value);
  const isNumberArray = (n?: number) => Array.isArray(value) && (n === undefined || value.length === n);
  switch (type) {
    case 'float':
      return typeof value === 'number' ? null : `expected a number, got ${got}`;
    case 'int':
      if (typeof value !== 'number') return `expected a whole number, got ${got}`;
      return Number.isInteger(value) ? null : `expected a whole number, got ${got}`;
    case 'bool':
      return typeof value === 'boolean' ? null : `expected true or false, got ${got}`;
    case 'vec2':
    case 'vec3':
    case 'vec4': {
      const n = VECTOR_SIZE[type];
      return isNumberArray(n) ? null : `expected ${n} numbers [${'xyzw'.slice(0, n).split('').join(', ')}], got ${got}`;
    }
    case 'genType':
      if (typeof value === 'number') return null;
      return Array.isArray(value) && value.length >= 2 && value.length <= 4
        ? null
        : `expected a number or 2 to 4 numbers, got ${got}`;
    case 'ramp':
      return v.is(RampValueSchema, value) ? null : `expected a colour ramp { "interpolation", "stops" }, got ${got}`;
    case 'float[16]':
      return isNumberArray(16) ? null : `expected 16 numbers, got ${got}`;
    case 'vec4[16]':
      return isNumberArray(64) ? null : `expected 64 numbers (16 RGBA colours), got ${got}`;
    default:
      return null;
  }
}
