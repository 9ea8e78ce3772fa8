/**
 * Pressing a parameter widget. Sliders, numbers, vector components and seeds change by
 * dragging (Shift: fine, Ctrl: snap to step), each drag one undo step that updates
 * uniforms only; a click without travel opens typed entry. Toggles flip on click;
 * colours, ramps and enums open their editor.
 */
import type { WidgetLayout } from '../layout';
import {
  clampValue,
  componentAt,
  componentOf,
  dragRate,
  isInteger,
  onSeedDice,
  snap,
  withComponent,
} from '../widgetValues';
import { DRAG_THRESHOLD_PX, type Tool, type ToolContext, type ToolOverlay, type ToolPointer } from './Tool';

const DRAGGABLE = new Set(['slider', 'number', 'vector', 'seed']);

export class WidgetTool implements Tool {
  readonly cursor: string;
  private dragging = false;
  private readonly component: number;
  private readonly startValue: number;

  constructor(
    private readonly ctx: ToolContext,
    private readonly start: ToolPointer,
    private readonly node: string,
    private readonly widget: WidgetLayout,
  ) {
    this.component = componentAt(widget, start.world.x);
    this.startValue = componentOf(widget.value, this.component);
    this.cursor = DRAGGABLE.has(widget.kind) ? 'ew-resize' : 'pointer';
  }

  move(p: ToolPointer): void {
    if (!DRAGGABLE.has(this.widget.kind)) return;
    const dx = p.screen.x - this.start.screen.x;
    if (!this.dragging) {
      if (Math.abs(dx) < DRAG_THRESHOLD_PX) return;
      this.dragging = true;
      this.ctx.actions.beginGesture();
    }
    const widthPx = (this.widget.rect.w / Math.max(1, this.widget.size)) * this.ctx.camera().zoom;
    let x = this.startValue + dx * dragRate(this.widget, widthPx, p.shift);
    if (p.ctrl) x = snap(x, this.widget.spec);
    x = clampValue(x, this.widget.spec, isInteger(this.widget));
    this.ctx.actions.setParam(this.node, this.widget.param, withComponent(this.widget.value, this.component, x));
  }

  up(p: ToolPointer): void {
    if (this.dragging) {
      this.move(p);
      this.ctx.actions.endGesture();
      return;
    }
    const w = this.widget;
    if (w.kind === 'toggle') this.ctx.actions.setParam(this.node, w.param, !(w.value === true || w.value === 1));
    else if (w.kind === 'seed' && onSeedDice(w, p.world.x))
      this.ctx.actions.setParam(this.node, w.param, Math.floor(Math.random() * 100000));
    else this.ctx.ui.editWidget(this.node, w, p.screen, this.component);
  }

  cancel(): void {
    if (this.dragging) this.ctx.actions.cancelGesture();
    this.dragging = false;
  }

  overlay(): ToolOverlay {
    return null;
  }
}
