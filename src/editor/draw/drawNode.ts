/**
 * One node at any zoom. Far: a coloured card with its preview and a screen-sized label
 * above it. Closer: header title, port labels and types, widgets. Closest: the code box
 * (drawCode). Detail fades with semanticZoom's opacities, so nothing pops.
 */
import type { Diagnostic } from '../../graph/diagnostic';
import type { NodeLayout, PortLayout } from '../layout';
import { detailAlpha, textAlpha, titleInHeader, widgetAlpha } from '../semanticZoom';
import { COLORS, FONT_SANS, SOCKET_COLORS } from '../theme';
import { fitText, roundRect, shade } from './canvasUtil';
import { drawCode } from './drawCode';
import { shownPreviewRect } from '../shownPreviewRect';
import { atlasFor } from './ThumbnailAtlas';
import { drawWidget, setWidgetTextZoom } from './drawWidgets';
import { drawPlaceholder } from './drawPlaceholder';
import { rangeMark } from '../../render/preview/previewDisplay';
import { CARD_LABEL_LINES, CARD_LABEL_PX, MAX_CARD_WIDTHS } from './cardLabels';
import { wrapText } from './wrapText';

/** A node preview image as the canvas draws it (PreviewService's PreviewImage fits). */
export interface PreviewPicture {
  readonly source: CanvasImageSource;
  readonly width: number;
  readonly height: number;
  readonly stale: boolean;
  /** Bumps when the pixels change (PreviewImage has it); lets far-away previews be cached in an atlas. */
  readonly version?: number;
  /** The range the picture is mapped from (a signed output's [-1, 1]): marked "±1" in its corner. */
  readonly range?: readonly [number, number] | null;
}

/** Per-node state the drawing needs besides the layout. */
export interface NodeDrawState {
  readonly selected: boolean;
  readonly active: boolean;
  readonly preview: PreviewPicture | null;
  readonly errors: readonly Diagnostic[];
  /** CodeMirror overlays the code box (the canvas draws only the box). */
  readonly codeMounted: boolean;
  /** The widget under the pointer. */
  readonly hotWidget: string | null;
  /** The most world units the far-away label may take (cardLabels.ts); MAX_CARD_WIDTHS card widths without it. */
  readonly labelWidth?: number;
  /** What genType stands for on this node (shownGenTypes.ts), for its port type labels. */
  readonly genType?: string | null;
}

const RADIUS = 6;
/** Below this card width on screen a node is drawn as a plain card: the detail could not be seen. */
const LOD_CARD_PX = 56;

/** Hundreds of nodes far away: rectangles and the preview only, so panning stays smooth. */
function drawTinyCard(ctx: CanvasRenderingContext2D, l: NodeLayout, zoom: number, s: NodeDrawState): void {
  const { x, y, w, h } = l.rect;
  ctx.fillStyle = l.color;
  ctx.fillRect(x, y, w, h);
  const r = l.preview;
  if (r && s.preview) atlasFor(ctx).draw(ctx, l.node.id, s.preview, x + 4, r.y, w - 8, w - 8);
  if (s.selected || s.errors.length) {
    ctx.lineWidth = 2 / zoom;
    ctx.strokeStyle = s.errors.some((d) => d.severity === 'error')
      ? COLORS.error
      : s.active
        ? COLORS.nodeActive
        : COLORS.nodeSelected;
    ctx.strokeRect(x, y, w, h);
  }
  // the label fades out with the card's size, from the card-sized to the smallest cards
  drawCardLabel(ctx, l, zoom, s.labelWidth);
}
const TITLE_FONT = 12;
const LABEL_FONT = 10;

/** Draws a node in world space. */
export function drawNode(ctx: CanvasRenderingContext2D, l: NodeLayout, zoom: number, s: NodeDrawState): void {
  if (l.rect.w * zoom < LOD_CARD_PX) return drawTinyCard(ctx, l, zoom, s);
  const { x, y, w, h } = l.rect;
  const detail = detailAlpha(zoom);
  const hasError = s.errors.some((d) => d.severity === 'error');
  // drop shadow: an offset fill is far cheaper than shadowBlur with hundreds of nodes
  ctx.beginPath();
  roundRect(ctx, x + 2, y + 3, w, h, RADIUS);
  ctx.fillStyle = 'rgba(0,0,0,0.35)';
  ctx.fill();
  ctx.beginPath();
  roundRect(ctx, x, y, w, h, RADIUS);
  ctx.fillStyle = COLORS.nodeBody;
  ctx.fill();
  // header: the node's colour, filling the whole card when far away
  const headerH = l.header.h + (1 - detail) * (h - l.header.h);
  ctx.beginPath();
  roundRect(ctx, x, y, w, headerH, detail > 0.99 ? [RADIUS, RADIUS, 0, 0] : RADIUS);
  const g = ctx.createLinearGradient(0, y, 0, y + l.header.h);
  g.addColorStop(0, shade(l.color, 0.08));
  g.addColorStop(1, shade(l.color, -0.12));
  ctx.fillStyle = detail > 0.99 ? g : l.color;
  ctx.fill();
  // the title keeps a readable screen size (at least 10 px); when the header cannot hold it
  // whole, it stays above the card (drawCardLabel) as when far away
  ctx.font = `600 ${Math.max(TITLE_FONT, 10 / zoom)}px ${FONT_SANS}`;
  const room = w - 20 - (hasError ? 16 : 0);
  const inHeader = titleInHeader(zoom, fitText(ctx, l.title, room) === l.title);
  if (inHeader) {
    ctx.textBaseline = 'middle';
    ctx.textAlign = 'left';
    ctx.fillStyle = '#fff';
    ctx.fillText(l.title, x + 9, y + l.header.h / 2 + 0.5);
  }
  if (hasError) drawErrorMark(ctx, x + w - 14, y + l.header.h / 2, zoom);
  if (l.placeholder) drawPlaceholder(ctx, l, zoom, detail);
  if (l.preview) drawPreview(ctx, l, s.preview, zoom, detail);
  if (detail > 0.01) {
    ctx.globalAlpha = detail;
    const labelA = textAlpha(LABEL_FONT, zoom);
    setWidgetTextZoom(zoom);
    const widgetsA = widgetAlpha(zoom);
    if (widgetsA > 0.01) {
      ctx.globalAlpha = widgetsA;
      for (const wd of l.widgets) drawWidget(ctx, wd, zoom, s.hotWidget === wd.param);
      ctx.globalAlpha = detail;
    }
    if (labelA > 0.01) {
      ctx.globalAlpha = detail * labelA;
      ctx.font = `${LABEL_FONT}px ${FONT_SANS}`;
      ctx.textBaseline = 'middle';
      for (const p of l.outputs) {
        ctx.textAlign = 'right';
        ctx.fillStyle = COLORS.text;
        ctx.fillText(p.name, x + w - 12, p.socket.y + 0.5);
        const typeA = textAlpha(LABEL_FONT - 2, zoom);
        if (typeA > 0.01) {
          ctx.globalAlpha = detail * typeA;
          ctx.fillStyle = COLORS.textFaint;
          const nameW = ctx.measureText(p.name).width;
          ctx.font = `${LABEL_FONT - 2}px ${FONT_SANS}`;
          ctx.fillText(p.type === 'genType' ? (s.genType ?? p.type) : p.type, x + w - 16 - nameW, p.socket.y + 0.5);
          ctx.font = `${LABEL_FONT}px ${FONT_SANS}`;
          ctx.globalAlpha = detail * labelA;
        }
      }
    }
    ctx.globalAlpha = detail;
    drawCode(
      ctx,
      l,
      zoom,
      s.codeMounted,
      s.errors.filter((d) => d.line !== undefined && d.code !== 'glsl-output').map((d) => d.line ?? 0),
    );
    ctx.globalAlpha = 1;
  }
  for (const p of l.outputs) drawSocket(ctx, p, zoom);
  for (const p of l.inputs) drawSocket(ctx, p, zoom);
  // outline: error red, active orange, selected white
  if (s.selected || hasError) {
    ctx.beginPath();
    roundRect(ctx, x - 1 / zoom, y - 1 / zoom, w + 2 / zoom, h + 2 / zoom, RADIUS + 1 / zoom);
    ctx.lineWidth = (s.selected ? 2 : 1.5) / zoom;
    ctx.strokeStyle = s.active ? COLORS.nodeActive : s.selected ? COLORS.nodeSelected : COLORS.error;
    ctx.stroke();
  } else {
    ctx.beginPath();
    roundRect(ctx, x, y, w, h, RADIUS);
    ctx.lineWidth = 1 / zoom;
    ctx.strokeStyle = COLORS.nodeBorder;
    ctx.stroke();
  }
  if (hasError) drawErrorBadge(ctx, l, s.errors, zoom);
  if (!inHeader) drawCardLabel(ctx, l, zoom, s.labelWidth);
}

function drawPreview(
  ctx: CanvasRenderingContext2D,
  l: NodeLayout,
  pic: PreviewPicture | null,
  zoom: number,
  detail: number,
): void {
  // far away the preview grows to fill the card below the (thin) header
  const { x: px, y: py, w: pw, h: ph } = shownPreviewRect(l, detail)!;
  ctx.save();
  ctx.beginPath();
  roundRect(ctx, px, py, pw, ph, 3);
  ctx.clip();
  if (pic) {
    ctx.imageSmoothingEnabled = true;
    ctx.imageSmoothingQuality = 'high';
    ctx.drawImage(pic.source, px, py, pw, ph);
  } else {
    ctx.fillStyle = '#202024';
    ctx.fillRect(px, py, pw, ph);
  }
  ctx.restore();
  ctx.beginPath();
  roundRect(ctx, px, py, pw, ph, 3);
  ctx.lineWidth = 1 / zoom;
  ctx.strokeStyle = '#141416';
  ctx.stroke();
  if (pic?.range && pw * zoom >= 48) drawRangeMark(ctx, rangeMark(pic.range), px, py + ph, zoom);
  if (pic?.stale) {
    // a small pulsing dot: a newer render is on its way
    ctx.beginPath();
    ctx.arc(px + pw - 6, py + 6, 2.5, 0, Math.PI * 2);
    ctx.fillStyle = 'rgba(255,200,80,0.9)';
    ctx.fill();
  }
}

/** The mapped range ("±1") on a dark tab in the preview's bottom-left corner: black is -1 there, not 0. */
function drawRangeMark(ctx: CanvasRenderingContext2D, mark: string, x: number, bottom: number, zoom: number): void {
  // about 10 screen pixels high, never larger than at 100%
  const size = 10 / Math.max(zoom, 1);
  ctx.font = `${size}px ${FONT_SANS}`;
  const w = ctx.measureText(mark).width + size * 0.6;
  ctx.fillStyle = 'rgba(20,20,22,0.75)';
  ctx.fillRect(x, bottom - size * 1.3, w, size * 1.3);
  ctx.fillStyle = '#e8e8ea';
  ctx.textBaseline = 'middle';
  ctx.textAlign = 'left';
  ctx.fillText(mark, x + size * 0.3, bottom - size * 0.65);
}

function drawSocket(ctx: CanvasRenderingContext2D, p: PortLayout, zoom: number): void {
  const r = Math.max(4.5, Math.min(6, 4.5 / Math.sqrt(zoom) + 2));
  ctx.beginPath();
  if (p.type === 'genType') {
    // a diamond: the type is chosen per instance by what is connected
    ctx.moveTo(p.socket.x, p.socket.y - r);
    ctx.lineTo(p.socket.x + r, p.socket.y);
    ctx.lineTo(p.socket.x, p.socket.y + r);
    ctx.lineTo(p.socket.x - r, p.socket.y);
    ctx.closePath();
  } else ctx.arc(p.socket.x, p.socket.y, r, 0, Math.PI * 2);
  ctx.fillStyle = SOCKET_COLORS[p.type] ?? '#aaa';
  ctx.fill();
  ctx.lineWidth = 1.2 / zoom;
  ctx.strokeStyle = '#101012';
  ctx.stroke();
}

function drawErrorMark(ctx: CanvasRenderingContext2D, cx: number, cy: number, zoom: number): void {
  const r = Math.max(6, 7 / zoom);
  ctx.beginPath();
  ctx.arc(cx, cy, Math.min(r, 9), 0, Math.PI * 2);
  ctx.fillStyle = COLORS.error;
  ctx.fill();
  // the "!" as shapes, not text: it stays a clear mark at any size
  const s = Math.min(r, 9);
  ctx.fillStyle = '#fff';
  ctx.fillRect(cx - s * 0.12, cy - s * 0.55, s * 0.24, s * 0.7);
  ctx.beginPath();
  ctx.arc(cx, cy + s * 0.45, s * 0.14, 0, Math.PI * 2);
  ctx.fill();
}

/** The error message(s) under the node, wrapped to its width. */
function drawErrorBadge(
  ctx: CanvasRenderingContext2D,
  l: NodeLayout,
  errors: readonly Diagnostic[],
  zoom: number,
): void {
  const font = 9.5;
  const a = textAlpha(font, zoom);
  if (a < 0.02) return;
  const { x, y, w, h } = l.rect;
  ctx.font = `${font}px ${FONT_SANS}`;
  const lines: string[] = [];
  for (const d of errors.filter((e) => e.severity === 'error').slice(0, 3)) {
    const msg = (d.line !== undefined ? `line ${d.line}: ` : '') + d.message;
    lines.push(...wrap(ctx, msg, w - 16).slice(0, 4));
  }
  const lh = font * 1.35;
  const bh = lines.length * lh + 10;
  ctx.globalAlpha = a;
  ctx.beginPath();
  roundRect(ctx, x, y + h + 6, w, bh, 5);
  ctx.fillStyle = COLORS.errorBg;
  ctx.fill();
  ctx.lineWidth = 1 / zoom;
  ctx.strokeStyle = COLORS.error;
  ctx.stroke();
  ctx.fillStyle = '#ffb4b6';
  ctx.textAlign = 'left';
  ctx.textBaseline = 'middle';
  lines.forEach((line, i) => ctx.fillText(line, x + 8, y + h + 11 + lh * (i + 0.5)));
  ctx.globalAlpha = 1;
}

function wrap(ctx: CanvasRenderingContext2D, text: string, width: number): string[] {
  const out: string[] = [];
  let line = '';
  for (const word of text.split(/\s+/)) {
    const next = line ? `${line} ${word}` : word;
    if (ctx.measureText(next).width > width && line) {
      out.push(line);
      line = word;
    } else line = next;
  }
  if (line) out.push(line);
  return out;
}

/** The card label's font in world units at `zoom`. */
export function cardLabelFont(zoom: number): string {
  return `600 ${CARD_LABEL_PX / zoom}px ${FONT_SANS}`;
}

/** Far away: the label at a constant, readable screen size above the card. */
function drawCardLabel(
  ctx: CanvasRenderingContext2D,
  l: NodeLayout,
  zoom: number,
  maxWidth = l.rect.w * MAX_CARD_WIDTHS,
): void {
  const cardPx = l.rect.w * zoom;
  if (cardPx < 36) return;
  ctx.save();
  ctx.globalAlpha = Math.min(1, (cardPx - 36) / 20);
  ctx.font = cardLabelFont(zoom);
  ctx.textAlign = 'center';
  ctx.textBaseline = 'bottom';
  // two lines rather than a cut title: "Rotate about / axis", not "Rotate abo…"
  const lines = wrapText(l.title, maxWidth, CARD_LABEL_LINES, (t) => ctx.measureText(t).width);
  const lineH = (CARD_LABEL_PX + 2) / zoom;
  ctx.fillStyle = COLORS.text;
  lines.forEach((line, i) =>
    ctx.fillText(line, l.rect.x + l.rect.w / 2, l.rect.y - 4 / zoom - (lines.length - 1 - i) * lineH),
  );
  ctx.restore();
}
