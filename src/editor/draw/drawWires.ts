/** Wires between sockets, coloured by the output type, with the implicit conversion named on the wire. */
import type { Edge } from '../../graph/types';
import { inflate, intersects, type Point, type Rect } from '../geometry';
import { socketOf, type NodeLayout, type ShownType } from '../layout';
import { wireConversion } from '../portCompat';
import { textAlpha } from '../semanticZoom';
import { COLORS, FONT_SANS, SOCKET_COLORS } from '../theme';
import { wireControls, wirePoint } from '../wires';
import { roundRect } from './canvasUtil';

/** How to draw one wire. */
export interface WireStyle {
  readonly color: string;
  readonly width: number;
  readonly dashed?: boolean;
  readonly alpha?: number;
}

/** Strokes one wire in world space; widths are screen px. */
export function strokeWire(ctx: CanvasRenderingContext2D, a: Point, b: Point, zoom: number, style: WireStyle): void {
  const [p0, p1, p2, p3] = wireControls(a, b);
  ctx.globalAlpha = style.alpha ?? 1;
  ctx.beginPath();
  ctx.moveTo(p0.x, p0.y);
  ctx.bezierCurveTo(p1.x, p1.y, p2.x, p2.y, p3.x, p3.y);
  // a dark casing keeps wires legible over previews and other wires
  ctx.strokeStyle = 'rgba(0,0,0,0.55)';
  ctx.lineWidth = (style.width + 2) / zoom;
  ctx.setLineDash([]);
  ctx.stroke();
  ctx.strokeStyle = style.color;
  ctx.lineWidth = style.width / zoom;
  if (style.dashed) ctx.setLineDash([6 / zoom, 4 / zoom]);
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.globalAlpha = 1;
}

/** A pill naming a wire's conversion, at the wire's middle, and its rectangle (world units). */
export interface WireLabel {
  readonly at: Point;
  readonly text: string;
  readonly alpha: number;
  readonly rect: Rect;
}

const LABEL_FONT = 9;

/** The pill's rectangle around `at` (world units: the pill scales with the graph). */
function labelRect(ctx: CanvasRenderingContext2D, at: Point, text: string): Rect {
  ctx.font = `500 ${LABEL_FONT}px ${FONT_SANS}`;
  const w = ctx.measureText(text).width + 8,
    h = LABEL_FONT + 5;
  return { x: at.x - w / 2, y: at.y - h / 2, w, h };
}

/** Draws wire labels (those drawWires returned: the pills their own wire's cards would hide, drawn once the nodes are). */
export function drawWireLabels(ctx: CanvasRenderingContext2D, labels: readonly WireLabel[], zoom: number): void {
  for (const l of labels) drawConversion(ctx, l, zoom);
}

/** Draws a small pill naming the conversion. */
function drawConversion(ctx: CanvasRenderingContext2D, l: WireLabel, zoom: number): void {
  const { at: m, text: label } = l;
  const before = ctx.globalAlpha;
  ctx.globalAlpha = before * l.alpha;
  ctx.font = `500 ${LABEL_FONT}px ${FONT_SANS}`;
  const { x, y, w, h } = l.rect;
  ctx.beginPath();
  roundRect(ctx, x, y, w, h, h / 2);
  ctx.fillStyle = label === 'invalid' ? COLORS.errorBg : '#1b1b1e';
  ctx.fill();
  ctx.lineWidth = 1 / zoom;
  ctx.strokeStyle = label === 'invalid' ? COLORS.error : '#55555c';
  ctx.stroke();
  ctx.fillStyle = label === 'invalid' ? COLORS.error : COLORS.textDim;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.fillText(label, m.x, m.y + 0.5);
  ctx.globalAlpha = before;
}

/**
 * Draws every edge whose ends are laid out; `hidden` skips the edge being re-dragged. Wires
 * of one style share one path (hundreds of wires, a few strokes). Returns the conversion
 * pills that its wire's own cards would cover (two cards close side by side): the caller
 * draws them over the nodes (drawWireLabels).
 */
export function drawWires(
  ctx: CanvasRenderingContext2D,
  layouts: ReadonlyMap<string, NodeLayout>,
  edges: readonly Edge[],
  zoom: number,
  selection: ReadonlySet<string>,
  hidden: string | null,
  /** Opacity of every wire (inner graphs fade their wires in). */
  opacity = 1,
  /** World rectangles: only wires that may touch one of these are drawn (the context is clipped to them). */
  near?: readonly Rect[],
): WireLabel[] {
  const labels: { at: Point; text: string; ends: Rect[] }[] = [];
  const groups = new Map<string, { style: WireStyle; path: Path2D }>();
  const casing = new Path2D();
  for (const e of edges) {
    if (e.id === hidden) continue;
    const a = socketOf(layouts, e.from.node, e.from.port, 'out');
    const b = socketOf(layouts, e.to.node, e.to.port, 'in');
    if (!a || !b) continue;
    const [p0, p1, p2, p3] = wireControls(a.socket, b.socket);
    // a Bézier curve lies within its control points' hull; the pad holds the casing and a conversion's label
    if (near && !near.some((r) => intersects(r, inflate(hull(p0, p1, p2, p3), 40 / zoom)))) continue;
    const lit = selection.has(e.from.node) || selection.has(e.to.node);
    const conv = wireConversion(a.type, b.type);
    const style: WireStyle = {
      color: conv === 'invalid' ? COLORS.wireInvalid : lit ? COLORS.wireSelected : wireColor(a.type),
      width: lit ? 2.6 : 1.8,
      dashed: conv === 'invalid',
    };
    const key = `${style.color}|${style.width}|${style.dashed ? 1 : 0}`;
    let g = groups.get(key);
    if (!g) groups.set(key, (g = { style, path: new Path2D() }));
    for (const path of [g.path, casing]) {
      path.moveTo(p0.x, p0.y);
      path.bezierCurveTo(p1.x, p1.y, p2.x, p2.y, p3.x, p3.y);
    }
    if (conv !== '')
      labels.push({
        at: wirePoint(a.socket, b.socket, 0.5),
        text: conv,
        ends: [layouts.get(e.from.node)!.rect, layouts.get(e.to.node)!.rect],
      });
  }
  const before = ctx.globalAlpha;
  ctx.globalAlpha = before * opacity;
  // a dark casing keeps wires legible over previews and other wires
  ctx.strokeStyle = 'rgba(0,0,0,0.55)';
  ctx.lineWidth = 4 / zoom;
  ctx.stroke(casing);
  for (const { style, path } of groups.values()) {
    ctx.strokeStyle = style.color;
    ctx.lineWidth = style.width / zoom;
    ctx.setLineDash(style.dashed ? [6 / zoom, 4 / zoom] : []);
    ctx.stroke(path);
  }
  ctx.setLineDash([]);
  ctx.globalAlpha = before;
  const alpha = textAlpha(LABEL_FONT, zoom) * opacity;
  const above: WireLabel[] = [];
  if (alpha <= 0.02) return above;
  for (const { at, text, ends } of labels) {
    const l: WireLabel = { at, text, alpha, rect: labelRect(ctx, at, text) };
    if (ends.some((e) => intersects(e, l.rect))) above.push(l);
    else drawConversion(ctx, l, zoom);
  }
  return above;
}

/** The bounding box of four points. */
function hull(a: Point, b: Point, c: Point, d: Point): Rect {
  const x = Math.min(a.x, b.x, c.x, d.x),
    y = Math.min(a.y, b.y, c.y, d.y);
  return { x, y, w: Math.max(a.x, b.x, c.x, d.x) - x, h: Math.max(a.y, b.y, c.y, d.y) - y };
}

/** A wire's colour: its output type's socket colour, a little muted. */
export function wireColor(type: ShownType): string {
  return SOCKET_COLORS[type] ?? COLORS.wire;
}
