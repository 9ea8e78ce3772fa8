/** Value arithmetic for parameter widgets: ranges, drag steps, clamping, formatting. Pure. */
import type { ParamValue } from '../graph/types';
import type { InputSpec } from '../nodes/types';
import type { WidgetLayout } from './layout';

/** The range a slider spans: soft limits, else hard limits, else [0, 1]. */
export function sliderRange(spec: InputSpec): [number, number] {
  const lo = spec.softMin ?? spec.min ?? 0;
  const hi = spec.softMax ?? spec.max ?? 1;
  return hi > lo ? [lo, hi] : [lo, lo + 1];
}

/** Clamps to the hard limits and rounds ints. */
export function clampValue(v: number, spec: InputSpec, integer: boolean): number {
  let x = v;
  if (spec.min !== undefined) x = Math.max(spec.min, x);
  if (spec.max !== undefined) x = Math.min(spec.max, x);
  return integer ? Math.round(x) : x;
}

/** Whether a widget edits an integer. */
export function isInteger(w: WidgetLayout): boolean {
  return (
    w.kind === 'seed' ||
    w.kind === 'enum' ||
    (typeof w.value === 'number' && w.spec.step !== undefined && Number.isInteger(w.spec.step) && w.spec.step >= 1)
  );
}

/** Change of value per screen pixel dragged, for a widget `widthPx` wide on screen. Shift: ten times finer. */
export function dragRate(w: WidgetLayout, widthPx: number, fine: boolean): number {
  const k = fine ? 0.1 : 1;
  if (w.kind === 'slider') {
    const [lo, hi] = sliderRange(w.spec);
    return ((hi - lo) / Math.max(widthPx, 1)) * k;
  }
  if (isInteger(w)) return 0.25 * k;
  return (w.spec.step ?? 0.01) * k;
}

/** A scalar component of a widget's value (component i of a vector). */
export function componentOf(value: ParamValue, i: number): number {
  if (typeof value === 'number') return value;
  if (typeof value === 'boolean') return value ? 1 : 0;
  if (Array.isArray(value)) return Number(value[i] ?? 0);
  return 0;
}

/** `value` with component i replaced by `x`. */
export function withComponent(value: ParamValue, i: number, x: number): ParamValue {
  if (Array.isArray(value)) {
    const out = [...(value as readonly number[])];
    out[i] = x;
    return out;
  }
  return x;
}

/** Snaps to the widget's step (Ctrl while dragging). */
export function snap(x: number, spec: InputSpec): number {
  const step = spec.step ?? 0.1;
  return Math.round(x / step) * step;
}

/** Short display of a number: up to 3 decimals, no trailing zeros beyond one. */
export function formatNumber(x: number, integer = false): string {
  if (integer) return String(Math.round(x));
  if (!Number.isFinite(x)) return String(x);
  const s = x.toFixed(Math.abs(x) >= 100 ? 1 : 3);
  return s.replace(/(\.\d*?)0+$/, '$1').replace(/\.$/, '.0');
}

/** Which component of a vector widget a world x falls in. */
export function componentAt(w: WidgetLayout, worldX: number): number {
  if (w.kind !== 'vector' || w.size <= 1) return 0;
  const t = (worldX - w.rect.x) / w.rect.w;
  return Math.max(0, Math.min(w.size - 1, Math.floor(t * w.size)));
}

/** Whether a world x is on a seed widget's randomise button (its right end). */
export function onSeedDice(w: WidgetLayout, worldX: number): boolean {
  return w.kind === 'seed' && worldX >= w.rect.x + w.rect.w - w.rect.h;
}

const IMPLICIT_NAMES: Readonly<Record<NonNullable<InputSpec['implicit']>, string>> = {
  position: 'texture position',
  uv: 'texture uv',
  normal: 'surface normal',
};

/** What an unconnected input with an implicit coordinate reads instead of its value ("texture position"), or null. */
export function implicitName(spec: InputSpec): string | null {
  return spec.implicit ? IMPLICIT_NAMES[spec.implicit] : null;
}
