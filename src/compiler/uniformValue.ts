/**
 * Parameter values as uniform values: a ParamValue converted to the uniform's GLSL type
 * with the same rules the conversion table applies on wires (splat, average, truncate,
 * z = 0, alpha = 1), clamped to the input's hard limits; ramps as their four uniforms.
 */
import type { ParamValue, RampInterpolation, RampValue } from '../graph/types';
import type { InputSpec } from '../nodes/types';
import type { UniformType } from './types';

/** A uniform's value: numbers for float/int, booleans for bool, flat arrays for vectors and arrays. */
export type UniformData = number | boolean | readonly number[];

/** The int a ramp's `<name>_mode` uniform receives for each interpolation. */
export const RAMP_MODES: Readonly<Record<RampInterpolation, number>> = { linear: 0, constant: 1, smooth: 2 };

/** Stops a ramp uniform holds (the arrays are vec4[16] and float[16]). */
export const RAMP_STOPS = 16;

const SIZE: Readonly<Record<string, number>> = { float: 1, vec2: 2, vec3: 3, vec4: 4 };

/** `value` (or `fallback` when absent) as a uniform of `type`. */
export function uniformValue(type: UniformType, value: ParamValue | undefined, spec: InputSpec = {}): UniformData {
  switch (type) {
    case 'bool':
      return typeof value === 'boolean' ? value : scalarOf(value, spec) !== 0;
    case 'int':
      return clamp(Math.floor(scalarOf(value, spec)), spec);
    case 'float':
      return clamp(scalarOf(value, spec), spec);
    case 'float[16]':
      return padded(numbersOf(value), 16);
    case 'vec4[16]':
      return padded(numbersOf(value), 64);
    default:
      return vectorOf(value, SIZE[type], spec);
  }
}

function scalarOf(value: ParamValue | undefined, spec: InputSpec): number {
  if (typeof value === 'number') return finite(value);
  if (typeof value === 'boolean') return value ? 1 : 0;
  if (typeof value === 'string') {
    // An enum choice, stored by label or by value.
    const option = spec.options?.find((o) => o.label === value || String(o.value) === value);
    return option ? option.value : finite(Number(value));
  }
  if (Array.isArray(value)) {
    const n = Math.min(value.length, 3);
    if (n === 0) return 0;
    let sum = 0;
    for (let i = 0; i < n; i++) sum += finite(value[i]);
    return sum / n; // vecN -> float averages (rgb for vec4), as on wires
  }
  return 0;
}

function vectorOf(value: ParamValue | undefined, size: number, spec: InputSpec): number[] {
  if (!Array.isArray(value)) return new Array<number>(size).fill(clamp(scalarOf(value, spec), spec));
  const v = (value as readonly number[]).map((x) => clamp(finite(x), spec));
  if (v.length === 0) return new Array<number>(size).fill(0);
  if (v.length === 1) return new Array<number>(size).fill(v[0]);
  if (v.length >= size) return v.slice(0, size);
  const out = v.slice();
  while (out.length < size) out.push(size === 4 && out.length === 3 ? 1 : 0); // z = 0, alpha = 1
  return out;
}

function numbersOf(value: ParamValue | undefined): number[] {
  if (Array.isArray(value)) return (value as readonly number[]).map(finite);
  return typeof value === 'number' ? [finite(value)] : [];
}

function padded(values: number[], size: number): number[] {
  const out = values.slice(0, size);
  while (out.length < size) out.push(0);
  return out;
}

function finite(x: unknown): number {
  return typeof x === 'number' && Number.isFinite(x) ? x : 0;
}

function clamp(x: number, spec: InputSpec): number {
  if (spec.min !== undefined && x < spec.min) return spec.min;
  if (spec.max !== undefined && x > spec.max) return spec.max;
  return x;
}

/** The four uniforms of a colour ramp. */
export interface RampUniforms {
  readonly colors: readonly number[];
  readonly positions: readonly number[];
  readonly count: number;
  readonly mode: number;
}

/** A ramp value (stops sorted by position, at most 16) as its uniforms; unused slots repeat the last stop. */
export function rampUniforms(value: ParamValue | undefined): RampUniforms {
  const ramp = isRamp(value) ? value : { interpolation: 'linear' as const, stops: [] };
  const stops = [...ramp.stops].sort((a, b) => a.pos - b.pos).slice(0, RAMP_STOPS);
  if (stops.length === 0) stops.push({ pos: 0, color: [0, 0, 0, 1] });
  const colors: number[] = [];
  const positions: number[] = [];
  for (let i = 0; i < RAMP_STOPS; i++) {
    const stop = stops[Math.min(i, stops.length - 1)];
    positions.push(finite(stop.pos));
    for (let c = 0; c < 4; c++) colors.push(finite(stop.color[c] ?? (c === 3 ? 1 : 0)));
  }
  return { colors, positions, count: stops.length, mode: RAMP_MODES[ramp.interpolation] ?? 0 };
}

function isRamp(value: ParamValue | undefined): value is RampValue {
  return (
    typeof value === 'object' && value !== null && !Array.isArray(value) && Array.isArray((value as RampValue).stops)
  );
}
