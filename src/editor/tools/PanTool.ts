/** Drag-to-pan: the world follows the pointer. A press-and-release without travel is a click on empty space. */
import { panBy, type Camera } from '../camera';
import { DRAG_THRESHOLD_PX, type Tool, type ToolContext, type ToolOverlay, type ToolPointer } from './Tool';

export class PanTool implements Tool {
  readonly cursor = 'grabbing';
  private readonly startCamera: Camera;
  private moved = false;

  constructor(
    private readonly ctx: ToolContext,
    private readonly start: ToolPointer,
    /** Called on release when the pointer never travelled (a click). */
    private readonly onClick?: () => void,
  ) {
    this.startCamera = ctx.camera();
  }

  move(p: ToolPointer): void {
    const dx = p.screen.x - this.start.screen.x;
    const dy = p.screen.y - this.start.screen.y;
    if (!this.moved && Math.hypot(dx, dy) < DRAG_THRESHOLD_PX) return;
    this.moved = true;
    // pan from the camera at press time so rounding never accumulates
    this.ctx.setCamera(
      panBy({ ...this.startCamera, width: this.ctx.camera().width, height: this.ctx.camera().height }, dx, dy),
    );
  }

  up(): void {
    if (!this.moved) this.onClick?.();
  }

  cancel(): void {
    this.ctx.setCamera(this.startCamera);
  }

  overlay(): ToolOverlay {
    return null;
  }
}
