/** Wire geometry: a horizontal-tangent cubic Bezier from an output socket to an input socket. */
import type { Point } from './geometry';

/** The Bezier control points of a wire from `a` (output) to `b` (input). */
export function wireControls(a: Point, b: Point): [Point, Point, Point, Point] {
  const dx = Math.max(36, Math.abs(b.x - a.x) * 0.5, Math.min(120, Math.abs(b.y - a.y) * 0.35));
  return [a, { x: a.x + dx, y: a.y }, { x: b.x - dx, y: b.y }, b];
}

/** A point on the wire at parameter t in [0, 1]. */
export function wirePoint(a: Point, b: Point, t: number): Point {
  const [p0, p1, p2, p3] = wireControls(a, b);
  const s = 1 - t;
  const k0 = s * s * s,
    k1 = 3 * s * s * t,
    k2 = 3 * s * t * t,
    k3 = t * t * t;
  return { x: k0 * p0.x + k1 * p1.x + k2 * p2.x + k3 * p3.x, y: k0 * p0.y + k1 * p1.y + k2 * p2.y + k3 * p3.y };
}

/** Distance from `p` to the wire, by sampling it as a polyline (precise enough for picking). */
export function distanceToWire(a: Point, b: Point, p: Point, samples = 32): number {
  let best = Infinity;
  let prev = a;
  for (let i = 1; i <= samples; i++) {
    const q = wirePoint(a, b, i / samples);
    best = Math.min(best, distanceToSegment(p, prev, q));
    prev = q;
  }
  return best;
}

function distanceToSegment(p: Point, a: Point, b: Point): number {
  const vx = b.x - a.x,
    vy = b.y - a.y;
  const len2 = vx * vx + vy * vy;
  const t = len2 === 0 ? 0 : Math.max(0, Math.min(1, ((p.x - a.x) * vx + (p.y - a.y) * vy) / len2));
  return Math.hypot(p.x - (a.x + t * vx), p.y - (a.y + t * vy));
}
