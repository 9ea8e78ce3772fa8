/**
 * Moving the selected nodes. The whole drag is one undo step: the history is marked when
 * the pointer first travels (at once for a grab) and squashed on release; Escape bails back
 * to the start. Ctrl snaps to a 10-unit grid.
 */
import { DRAG_THRESHOLD_PX, type Tool, type ToolContext, type ToolOverlay, type ToolPointer } from './Tool';

const GRID = 10;

export class DragNodesTool implements Tool {
  readonly cursor = 'grabbing';
  private readonly startPositions = new Map<string, readonly [number, number]>();
  private dragging = false;

  constructor(
    private readonly ctx: ToolContext,
    private readonly start: ToolPointer,
    /** Called on release when the pointer never travelled (a click on the node). */
    private readonly onClick?: () => void,
    /** A grab (no button held): the nodes follow the pointer from the first move, however small. */
    grab = false,
  ) {
    const layouts = ctx.layouts();
    for (const id of ctx.selection()) {
      const l = layouts.get(id);
      if (l) this.startPositions.set(id, l.node.position);
    }
    if (grab && this.startPositions.size > 0) {
      this.dragging = true;
      this.ctx.actions.beginGesture();
    }
  }

  move(p: ToolPointer): void {
    const sx = p.screen.x - this.start.screen.x;
    const sy = p.screen.y - this.start.screen.y;
    if (!this.dragging) {
      if (Math.hypot(sx, sy) < DRAG_THRESHOLD_PX || this.startPositions.size === 0) return;
      this.dragging = true;
      this.ctx.actions.beginGesture();
    }
    const dx = p.world.x - this.start.world.x;
    const dy = p.world.y - this.start.world.y;
    const next = new Map<string, readonly [number, number]>();
    for (const [id, [x, y]] of this.startPositions) {
      let nx = x + dx,
        ny = y + dy;
      if (p.ctrl) {
        nx = Math.round(nx / GRID) * GRID;
        ny = Math.round(ny / GRID) * GRID;
      }
      next.set(id, [nx, ny]);
    }
    this.ctx.actions.setPositions(next);
  }

  up(p: ToolPointer): void {
    if (this.dragging) {
      this.move(p);
      this.ctx.actions.endGesture();
    } else this.onClick?.();
  }

  cancel(): void {
    if (this.dragging) this.ctx.actions.cancelGesture();
    this.dragging = false;
  }

  overlay(): ToolOverlay {
    return null;
  }
}
