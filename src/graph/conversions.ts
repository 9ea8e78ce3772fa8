/**
 * The one table of implicit conversions between port types (docs/architecture.md, "The compiler contract"). The compiler
 * applies it when an edge joins different types; the editor shows it on the wire.
 *
 *   float -> vecN      splat:            vec3(x)
 *   vecN  -> float     average (Blender): (v.x + v.y + v.z) / 3.0; vec4 averages rgb
 *   vecN  -> vecM, M<N truncate:         v.xy, v.xyz
 *   vec2  -> vec3      z = 0:            vec3(v, 0.0)
 *   vec2/vec3 -> vec4  alpha (w) = 1:    vec4(v, 0.0, 1.0), vec4(v, 1.0)
 *   int   -> float     float(i); int -> vecN via float
 *   float -> int       int(floor(x))
 *   bool  -> float/int 0 or 1; float/int -> bool: x != 0
 * vecN <-> int/bool have no conversion: such an edge is an error.
 */
import type { PortType } from './types';

const VECTOR_SIZE: Readonly<Record<PortType, number>> = { float: 1, vec2: 2, vec3: 3, vec4: 4, int: 0, bool: 0 };

/** Whether a value of type `from` can feed an input of type `to`. */
export function canConvert(from: PortType, to: PortType): boolean {
  return conversionKind(from, to) !== null;
}

/** A short name for the conversion, shown on the wire ('' when none is needed, null when impossible). */
export function conversionKind(from: PortType, to: PortType): string | null {
  if (from === to) return '';
  const a = VECTOR_SIZE[from];
  const b = VECTOR_SIZE[to];
  if (a > 0 && b > 0) {
    if (a === 1) return 'splat';
    if (b === 1) return 'average';
    if (b < a) return 'truncate';
    return b === 4 ? 'alpha 1' : 'z 0';
  }
  const scalar = (t: PortType) => t === 'float' || t === 'int' || t === 'bool';
  if (scalar(from) && scalar(to))
    return to === 'bool' ? 'nonzero' : from === 'bool' ? '0/1' : to === 'int' ? 'floor' : 'float';
  if (from === 'int' && b > 1) return 'splat';
  return null;
}

/** A GLSL expression converting `expr` of type `from` to type `to`; null when impossible. */
export function convertExpr(expr: string, from: PortType, to: PortType): string | null {
  const kind = conversionKind(from, to);
  if (kind === null) return null;
  if (kind === '') return expr;
  if (from === 'int' && VECTOR_SIZE[to] > 1) return `${to}(float(${expr}))`;
  if (from === 'bool') return to === 'float' ? `(${expr} ? 1.0 : 0.0)` : `(${expr} ? 1 : 0)`;
  if (to === 'bool') return from === 'float' ? `(${expr} != 0.0)` : `(${expr} != 0)`;
  if (to === 'int') return `int(floor(${expr}))`;
  if (to === 'float' && from === 'int') return `float(${expr})`;
  switch (kind) {
    case 'splat':
      return `${to}(${expr})`;
    case 'average':
      return from === 'vec2' ? `dot(${expr}, vec2(0.5))` : `dot((${expr}).xyz, vec3(1.0 / 3.0))`;
    case 'truncate':
      return `(${expr}).${'xyzw'.slice(0, VECTOR_SIZE[to])}`;
    case 'alpha 1':
      return from === 'vec2' ? `vec4(${expr}, 0.0, 1.0)` : `vec4(${expr}, 1.0)`;
    default: // 'z 0'
      return `vec3(${expr}, 0.0)`;
  }
}
