/**
 * How a group's inner graph sits inside its frame: a uniform scale and an offset from the
 * inner graph's units to the units of the graph around it, p_outer = p_inner * s + (x, y).
 * Nesting composes them; the camera and hit-testing invert them. Pure maths.
 */
import { inflate, type Point, type Rect } from '../geometry';

/** p_outer = p_inner * s + (x, y). */
export interface ScopeTransform {
  readonly s: number;
  readonly x: number;
  readonly y: number;
}

/** The identity transform. */
export const IDENTITY: ScopeTransform = { s: 1, x: 0, y: 0 };

/** `outer` after `inner`: maps through `inner` first. */
export function compose(outer: ScopeTransform, inner: ScopeTransform): ScopeTransform {
  return { s: outer.s * inner.s, x: inner.x * outer.s + outer.x, y: inner.y * outer.s + outer.y };
}

/** The inverse transform. */
export function invert(t: ScopeTransform): ScopeTransform {
  return { s: 1 / t.s, x: -t.x / t.s, y: -t.y / t.s };
}

/** A point through a transform. */
export function apply(t: ScopeTransform, p: Point): Point {
  return { x: p.x * t.s + t.x, y: p.y * t.s + t.y };
}

/** A rectangle through a transform. */
export function applyRect(t: ScopeTransform, r: Rect): Rect {
  return { x: r.x * t.s + t.x, y: r.y * t.s + t.y, w: r.w * t.s, h: r.h * t.s };
}

/** Room left around an inner graph inside its frame, in inner units: a margin, and more for big graphs. */
export function framePadding(bounds: Rect): number {
  return 48 + 0.04 * Math.max(bounds.w, bounds.h);
}

/** The inner graph's bounds with the frame's padding. */
export function paddedBounds(bounds: Rect): Rect {
  return inflate(bounds, framePadding(bounds));
}

/** The transform that fits `bounds` (padded) into `box`, centred: inner units -> outer units. */
export function fitTransform(box: Rect, bounds: Rect): ScopeTransform {
  const b = paddedBounds(bounds);
  const s = Math.min(box.w / b.w, box.h / b.h);
  return { s, x: box.x + (box.w - b.w * s) / 2 - b.x * s, y: box.y + (box.h - b.h * s) / 2 - b.y * s };
}
