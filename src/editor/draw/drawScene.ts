/**
 * One frame of the nested canvas. The graph the camera is in is drawn like any graph;
 * each group node of it then draws its inner graph inside its frame, clipped to it, at
 * the scale that fits (so inner nodes keep their own semantic zoom: cards far away, ports
 * and widgets closer, code closest), and so on at every depth while a frame is big
 * enough on screen to show anything. Inner wires fade in as their graph grows: at the
 * outer scale a group shows its nodes, not their wiring.
 */
import type { Diagnostic } from '../../graph/diagnostic';
import type { Edge } from '../../graph/types';
import { GROUP_TYPE } from '../../graph/types';
import type { Camera } from '../camera';
import { inflate, intersects, smoothstep, type Rect } from '../geometry';
import type { NodeLayout } from '../layout';
import { detailAlpha, textAlpha } from '../semanticZoom';
import type { ToolOverlay } from '../tools/Tool';
import { COLORS, FONT_SANS } from '../theme';
import type { Scene, ScreenTransform } from '../scopes/Scene';
import type { ScopePath } from '../scopes/scopePath';
import { fitText, parseHex, roundRect } from './canvasUtil';
import { drawGrid } from './drawGrid';
import { cardLabelFont, drawNode, type PreviewPicture } from './drawNode';
import { cardLabelWidths } from './cardLabels';
import { shownGenType } from '../shownGenTypes';
import { drawOverlay } from './drawOverlay';
import { drawWireLabels, drawWires } from './drawWires';

/** What one graph of the scene shows besides its layouts. */
export interface SceneGraph {
  readonly edges: readonly Edge[];
  /** Draw order, bottom to top. */
  readonly order: readonly string[];
  readonly selection: ReadonlySet<string>;
  readonly active: string | null;
  /** The active tool's overlay, in this graph's units (only in the graph the tool works in). */
  readonly overlay: ToolOverlay;
  readonly hiddenEdge: string | null;
  readonly hot: { node: string; widget: string } | null;
}

/** Everything a frame shows. */
export interface SceneFrame {
  readonly camera: Camera;
  readonly dpr: number;
  readonly scene: Scene;
  graph(path: ScopePath): SceneGraph | null;
  preview(path: ScopePath, node: string): PreviewPicture | null;
  errors(path: ScopePath, node: string): readonly Diagnostic[];
  codeMounted(path: ScopePath, node: string): boolean;
  /**
   * Screen rectangles (CSS px) the context is clipped to, when only they need drawing (the
   * pan layer's tiles, draw/PanLayer.ts): nodes and wires elsewhere are skipped, though every
   * node in view is still returned.
   */
  readonly damage?: readonly Rect[];
}

/** A node that was drawn, where, and at what zoom (previews and code editors follow these). */
export interface ShownNode {
  readonly path: ScopePath;
  readonly id: string;
  readonly layout: NodeLayout;
  readonly transform: ScreenTransform;
}

/** A frame smaller than this on screen (px) shows no inner graph: there would be nothing to see. */
export const MIN_FRAME_PX = 22;
/** Inner graphs are interactive once their nodes are this big (screen px per world unit). */
export const INTERACTIVE_ZOOM = 0.2;
const FRAME_RADIUS = 4;

/**
 * How far beyond its rectangle a node may draw (labels above far cards, outlines, badges),
 * in its graph's units at `zoom` screen px per unit: nodes are culled, and their pictures
 * redrawn, with this margin.
 */
export function nodeReach(zoom: number): number {
  return 60 / zoom + 40;
}

/** The background of a group's inner graph: the canvas colour, a little darker and tinted by the group's colour. */
export function innerBackground(color: string): string {
  const [r, g, b] = parseHex(color);
  const mix = (c: number, base: number) => Math.round(base * 0.9 + c * 0.1);
  return `rgb(${mix(r, 20)}, ${mix(g, 20)}, ${mix(b, 22)})`;
}

/** Draws a frame; returns the nodes that were drawn, at every depth. */
export function drawScene(ctx: CanvasRenderingContext2D, f: SceneFrame): ShownNode[] {
  const c = f.camera;
  const start = f.scene.drawRoot(c);
  const t = f.scene.screenTransform(c, start);
  ctx.setTransform(f.dpr, 0, 0, f.dpr, 0, 0);
  const owner = start.length ? f.scene.layouts(start.slice(0, -1)).get(start[start.length - 1]) : undefined;
  ctx.fillStyle = owner ? innerBackground(owner.color) : COLORS.background;
  ctx.fillRect(0, 0, c.width, c.height);
  const shown: ShownNode[] = [];
  drawGraphAt(ctx, f, start, t, { x: 0, y: 0, w: c.width, h: c.height }, shown, 1);
  ctx.setTransform(f.dpr, 0, 0, f.dpr, 0, 0);
  dimAround(ctx, f);
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  return shown;
}

/**
 * Inside a group, what lies around its frame (the group node and its graph, magnified) is
 * dimmed as the frame comes to fill the view: the graph you are in stands out, and the
 * way out stays visible. Starts from nothing where the camera enters the group, so it fades in.
 */
function dimAround(ctx: CanvasRenderingContext2D, f: SceneFrame): void {
  const path = f.camera.path ?? [];
  if (path.length === 0) return;
  const parent = path.slice(0, -1);
  const frame = f.scene.childFrame(parent, path[path.length - 1]);
  if (!frame) return;
  const t = f.scene.screenTransform(f.camera, parent);
  const r = {
    x: frame.box.x * t.zoom + t.x,
    y: frame.box.y * t.zoom + t.y,
    w: frame.box.w * t.zoom,
    h: frame.box.h * t.zoom,
  };
  const { width: w, height: h } = f.camera;
  const fill = Math.max(r.w / w, r.h / h);
  const a = 0.78 * smoothstep(0.6, 0.9, fill);
  if (a < 0.01) return;
  ctx.fillStyle = `rgba(14, 14, 16, ${a.toFixed(3)})`;
  ctx.beginPath();
  ctx.rect(0, 0, w, h);
  // the frame is a hole (even-odd), with its rounded corners
  roundRect(ctx, r.x, r.y, r.w, r.h, FRAME_RADIUS * t.zoom);
  ctx.fill('evenodd');
}

function setTransform(ctx: CanvasRenderingContext2D, t: ScreenTransform, dpr: number): void {
  ctx.setTransform(t.zoom * dpr, 0, 0, t.zoom * dpr, t.x * dpr, t.y * dpr);
}

/** Draws the graph at `path` through `t`, limited to the screen rectangle `clip`; `wires` scales the wires' opacity. */
function drawGraphAt(
  ctx: CanvasRenderingContext2D,
  f: SceneFrame,
  path: ScopePath,
  t: ScreenTransform,
  clip: Rect,
  shown: ShownNode[],
  wires: number,
): void {
  const g = f.graph(path);
  if (!g) return;
  const layouts = f.scene.layouts(path);
  setTransform(ctx, t, f.dpr);
  const z = t.zoom;
  const world = (r: Rect, pad = 0): Rect =>
    inflate({ x: (r.x - t.x) / z, y: (r.y - t.y) / z, w: r.w / z, h: r.h / z }, pad);
  const damage = f.damage?.map((d) => intersection(d, clip)).filter((d): d is Rect => d !== null) ?? null;
  // the grid of the part on screen (or of its damaged parts): a camera over each rectangle
  for (const r of damage ?? [clip]) {
    const v = world(r);
    drawGrid(ctx, { x: v.x + v.w / 2, y: v.y + v.h / 2, zoom: z, width: r.w, height: r.h });
  }
  const margin = nodeReach(z);
  const cull = world(clip, margin);
  const near = damage?.map((d) => world(d, margin)) ?? null;
  const above =
    wires > 0.01 ? drawWires(ctx, layouts, g.edges, z, g.selection, g.hiddenEdge, wires, near ?? undefined) : [];
  // from every node of the graph, not those in view: a tile of the pan layer shortens a label as the next one does
  const labels = labelWidths(ctx, layouts, z);
  for (const id of g.order) {
    const l = layouts.get(id);
    if (!l || !intersects(l.rect, cull)) continue;
    shown.push({ path, id, layout: l, transform: t });
    // a group's frame is drawn whatever the damage: the nodes inside it are found by drawing it
    if (near && !l.inner && !near.some((r) => intersects(l.rect, r))) continue;
    if (l.node.type === GROUP_TYPE) drawStack(ctx, l, z);
    drawNode(ctx, l, z, {
      selected: g.selection.has(id),
      active: g.active === id,
      preview: f.preview(path, id),
      errors: f.errors(path, id),
      codeMounted: f.codeMounted(path, id),
      hotWidget: g.hot?.node === id ? g.hot.widget : null,
      labelWidth: labels.get(l),
      genType: shownGenType(id, layouts, g.edges),
    });
    if (l.inner) drawFrame(ctx, f, path, l, t, clip, shown);
  }
  drawWireLabels(ctx, above, z);
  drawOverlay(ctx, g.overlay, z);
}

const titleWidths = new Map<string, number>();
const labelWidthCache = new WeakMap<
  ReadonlyMap<string, NodeLayout>,
  { readonly zoom: number; readonly widths: Map<NodeLayout, number> }
>();

/** The card label widths of a graph at a zoom, kept while neither changes (a pan draws several tiles a frame). */
function labelWidths(
  ctx: CanvasRenderingContext2D,
  layouts: ReadonlyMap<string, NodeLayout>,
  zoom: number,
): Map<NodeLayout, number> {
  const hit = labelWidthCache.get(layouts);
  if (hit && hit.zoom === zoom) return hit.widths;
  const widths = cardLabelWidths(layouts.values(), zoom, (title) => titleWidth(ctx, title));
  labelWidthCache.set(layouts, { zoom, widths });
  return widths;
}

/** A card label's width on screen (px). */
function titleWidth(ctx: CanvasRenderingContext2D, title: string): number {
  let w = titleWidths.get(title);
  if (w === undefined) {
    ctx.save();
    ctx.font = cardLabelFont(1);
    w = ctx.measureText(title).width;
    ctx.restore();
    if (titleWidths.size > 4000) titleWidths.clear();
    titleWidths.set(title, w);
  }
  return w;
}

/** Two cards peeking out behind a group node: it holds more than one node. */
function drawStack(ctx: CanvasRenderingContext2D, l: NodeLayout, zoom: number): void {
  const { x, y, w, h } = l.rect;
  for (const [d, fill] of [
    [7, '#1f1f23'],
    [3.5, '#26262a'],
  ] as const) {
    ctx.beginPath();
    roundRect(ctx, x + d, y + d, w, h, 6);
    ctx.fillStyle = fill;
    ctx.fill();
    ctx.lineWidth = 1 / zoom;
    ctx.strokeStyle = l.color;
    ctx.globalAlpha = 0.55;
    ctx.stroke();
    ctx.globalAlpha = 1;
  }
}

/** A group node's frame: its inner graph, clipped to the frame, then the frame's border and name on top. */
function drawFrame(
  ctx: CanvasRenderingContext2D,
  f: SceneFrame,
  path: ScopePath,
  l: NodeLayout,
  t: ScreenTransform,
  clip: Rect,
  shown: ShownNode[],
): void {
  const box = l.inner as Rect;
  const z = t.zoom;
  const detail = detailAlpha(z);
  if (detail < 0.01) return;
  const screen = { x: box.x * z + t.x, y: box.y * z + t.y, w: box.w * z, h: box.h * z };
  const visible = intersection(screen, clip);
  ctx.globalAlpha = detail;
  ctx.beginPath();
  roundRect(ctx, box.x, box.y, box.w, box.h, FRAME_RADIUS);
  ctx.fillStyle = innerBackground(l.color);
  ctx.fill();
  ctx.globalAlpha = 1;
  const frame = f.scene.childFrame(path, l.node.id);
  if (frame && visible && screen.w >= MIN_FRAME_PX) {
    const inner: ScreenTransform = {
      zoom: z * frame.transform.s,
      x: t.x + frame.transform.x * z,
      y: t.y + frame.transform.y * z,
    };
    ctx.save();
    ctx.beginPath();
    roundRect(ctx, box.x, box.y, box.w, box.h, FRAME_RADIUS);
    ctx.clip();
    ctx.globalAlpha = detail;
    // inner wires are hidden at the outer scale and fade in as the inner graph grows
    drawGraphAt(ctx, f, [...path, l.node.id], inner, visible, shown, smoothstep(0.07, 0.16, inner.zoom));
    ctx.restore();
    setTransform(ctx, t, f.dpr);
  }
  ctx.globalAlpha = detail;
  ctx.beginPath();
  roundRect(ctx, box.x, box.y, box.w, box.h, FRAME_RADIUS);
  ctx.lineWidth = 1.5 / z;
  ctx.strokeStyle = l.color;
  ctx.stroke();
  // the group's name inside its frame once the frame is big enough to be a place
  const nameA = smoothstep(260, 420, screen.w) * textAlpha(10, z * 4);
  if (nameA > 0.02) {
    const px = 11 / z;
    ctx.globalAlpha = nameA;
    ctx.font = `600 ${px}px ${FONT_SANS}`;
    ctx.textAlign = 'left';
    ctx.textBaseline = 'top';
    ctx.fillStyle = l.color;
    ctx.fillText(fitText(ctx, `▣ ${l.title}`, box.w - 16 / z), box.x + 8 / z, box.y + 6 / z);
  }
  ctx.globalAlpha = 1;
}

function intersection(a: Rect, b: Rect): Rect | null {
  const x = Math.max(a.x, b.x),
    y = Math.max(a.y, b.y);
  const x1 = Math.min(a.x + a.w, b.x + b.w),
    y1 = Math.min(a.y + a.h, b.y + b.h);
  return x1 > x && y1 > y ? { x, y, w: x1 - x, h: y1 - y } : null;
}
