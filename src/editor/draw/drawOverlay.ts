/** The active tool's overlay over the graph: the wire being dragged, the selection box. */
import type { ToolOverlay } from '../tools/Tool';
import { COLORS } from '../theme';
import { strokeWire, wireColor } from './drawWires';

/** Draws a tool's live overlay (the wire being dragged, the selection box) in world space. */
export function drawOverlay(ctx: CanvasRenderingContext2D, o: ToolOverlay, zoom: number): void {
  if (!o) return;
  if (o.kind === 'wire') {
    const color = o.valid === false ? COLORS.wireInvalid : o.valid ? '#ffffff' : wireColor(o.type);
    strokeWire(ctx, o.from, o.to, zoom, { color, width: 2.4, dashed: o.valid === false });
    return;
  }
  const x = Math.min(o.a.x, o.b.x),
    y = Math.min(o.a.y, o.b.y);
  const w = Math.abs(o.a.x - o.b.x),
    h = Math.abs(o.a.y - o.b.y);
  ctx.fillStyle = COLORS.selectionBox;
  ctx.fillRect(x, y, w, h);
  ctx.lineWidth = 1 / zoom;
  ctx.setLineDash([4 / zoom, 3 / zoom]);
  ctx.strokeStyle = COLORS.selectionBoxBorder;
  ctx.strokeRect(x, y, w, h);
  ctx.setLineDash([]);
}
