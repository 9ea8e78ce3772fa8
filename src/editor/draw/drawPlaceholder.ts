/**
 * A placeholder node's card (placeholderNode.ts): the body hatched so it reads as "not a
 * working node" at any zoom, and a box naming the unknown type with the stored values
 * listed read-only. Drawn over the card drawNode has drawn (header, ports, wires' labels).
 */
import type { NodeLayout } from '../layout';
import { PLACEHOLDER_HEAD_H, PLACEHOLDER_ROW_H } from '../../session/placeholderNode';
import { textAlpha } from '../semanticZoom';
import { COLORS, FONT_MONO, FONT_SANS } from '../theme';
import { fitText, roundRect } from './canvasUtil';

const HATCH = 'rgba(255,255,255,0.055)';
const HATCH_STEP = 9;
const FONT = 9.5;
const ROW_FONT = 8.5;

/** Draws the hatching and the type box of a placeholder (a no-op for other nodes). */
export function drawPlaceholder(ctx: CanvasRenderingContext2D, l: NodeLayout, zoom: number, detail: number): void {
  const box = l.placeholder;
  if (!box) return;
  hatch(ctx, l, zoom);
  if (detail < 0.01) return;
  const { x, y, w, h } = box.rect;
  ctx.save();
  ctx.globalAlpha = detail;
  ctx.beginPath();
  roundRect(ctx, x, y, w, h, 4);
  ctx.fillStyle = 'rgba(20,20,23,0.88)';
  ctx.fill();
  ctx.setLineDash([3 / zoom, 2 / zoom]);
  ctx.lineWidth = 1 / zoom;
  ctx.strokeStyle = COLORS.textFaint;
  ctx.stroke();
  ctx.setLineDash([]);
  const a = textAlpha(FONT, zoom);
  if (a > 0.01) {
    ctx.globalAlpha = detail * a;
    ctx.textAlign = 'left';
    ctx.textBaseline = 'middle';
    ctx.font = `600 ${FONT}px ${FONT_SANS}`;
    ctx.fillStyle = COLORS.text;
    ctx.fillText(fitText(ctx, 'Unknown node type:', w - 12), x + 6, y + 9);
    ctx.font = `${FONT}px ${FONT_MONO}`;
    ctx.fillStyle = '#f0d28a';
    ctx.fillText(fitText(ctx, l.node.type, w - 12), x + 6, y + 21);
    const ra = textAlpha(ROW_FONT, zoom);
    ctx.globalAlpha = detail * ra;
    ctx.font = `${ROW_FONT}px ${FONT_SANS}`;
    box.rows.forEach((row, i) => {
      const cy = y + PLACEHOLDER_HEAD_H + PLACEHOLDER_ROW_H * (i + 0.5);
      ctx.fillStyle = COLORS.textDim;
      ctx.textAlign = 'left';
      ctx.fillText(fitText(ctx, row.name, w * 0.45), x + 6, cy);
      ctx.fillStyle = COLORS.text;
      ctx.textAlign = 'right';
      ctx.fillText(fitText(ctx, row.value, w * 0.5 - 8), x + w - 6, cy);
    });
  }
  ctx.restore();
}

/** Diagonal lines over the body below the header. */
function hatch(ctx: CanvasRenderingContext2D, l: NodeLayout, zoom: number): void {
  const { x, y, w, h } = l.rect;
  const top = y + l.header.h;
  ctx.save();
  ctx.beginPath();
  ctx.rect(x, top, w, h - l.header.h);
  ctx.clip();
  ctx.beginPath();
  for (let d = -h; d < w; d += HATCH_STEP) {
    ctx.moveTo(x + d, y + h);
    ctx.lineTo(x + d + h, y);
  }
  ctx.lineWidth = Math.max(1.2, 1 / zoom);
  ctx.strokeStyle = HATCH;
  ctx.stroke();
  ctx.restore();
}
