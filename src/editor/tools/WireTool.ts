/**
 * Dragging a wire. From an output: a new wire, dropped on an input to connect, or in empty
 * space to open the palette listing only nodes that can take it. From a connected input:
 * the wire's end is picked up, to be dropped on another input (reconnect) or in empty
 * space (disconnect). From an unconnected input: a wire drawn backwards to an output.
 * Each completed drag is one undo step.
 */
import type { PortRef } from '../../graph/types';
import type { Point } from '../geometry';
import type { PortLayout } from '../layout';
import { DRAG_THRESHOLD_PX, type Tool, type ToolContext, type ToolOverlay, type ToolPointer } from './Tool';

export class WireTool implements Tool {
  readonly cursor = 'crosshair';
  /** The fixed end: an output (forward) or an input (reverse). */
  private readonly anchor: { ref: PortRef; port: PortLayout; reverse: boolean };
  /** The edge picked up from an input, when the drag started on a connected input. */
  private readonly detached: { id: string; from: PortRef } | null;
  private cursorWorld: Point;
  private target: { ref: PortRef; port: PortLayout } | null = null;
  private moved = false;

  constructor(
    private readonly ctx: ToolContext,
    private readonly start: ToolPointer,
    node: string,
    port: PortLayout,
  ) {
    this.cursorWorld = start.world;
    const existing = port.side === 'in' ? ctx.edgesInto(node, port.name)[0] : undefined;
    if (existing) {
      this.detached = existing;
      const src = ctx
        .layouts()
        .get(existing.from.node)
        ?.outputs.find((o) => o.name === existing.from.port);
      this.anchor = src
        ? { ref: existing.from, port: src, reverse: false }
        : { ref: { node, port: port.name }, port, reverse: true };
    } else {
      this.detached = null;
      this.anchor = { ref: { node, port: port.name }, port, reverse: port.side === 'in' };
    }
  }

  move(p: ToolPointer): void {
    if (Math.hypot(p.screen.x - this.start.screen.x, p.screen.y - this.start.screen.y) >= DRAG_THRESHOLD_PX)
      this.moved = true;
    this.cursorWorld = p.world;
    const hit = this.ctx.hit(p.world);
    const wantSide = this.anchor.reverse ? 'out' : 'in';
    this.target =
      hit.kind === 'socket' && hit.port.side === wantSide
        ? { ref: { node: hit.node, port: hit.port.name }, port: hit.port }
        : null;
    this.ctx.redraw();
  }

  private problem(): string | null {
    if (!this.target) return null;
    const [from, to] = this.anchor.reverse ? [this.target.ref, this.anchor.ref] : [this.anchor.ref, this.target.ref];
    return this.ctx.connectProblem(from, to);
  }

  up(p: ToolPointer): void {
    this.move(p);
    if (!this.moved) return;
    const a = this.ctx.actions;
    if (this.target) {
      const problem = this.problem();
      if (problem !== null) {
        // the red dashed wire said no while dragging; after the drop, say why
        this.ctx.ui.notify(`Not connected: ${problem}`, 'error');
        return;
      }
      const [from, to] = this.anchor.reverse ? [this.target.ref, this.anchor.ref] : [this.anchor.ref, this.target.ref];
      if (
        this.detached &&
        this.detached.from.node === from.node &&
        this.detached.from.port === from.port &&
        this.isSameInput(to)
      )
        return;
      a.beginGesture();
      if (this.detached) a.disconnect(this.detached.id);
      a.connect(from, to);
      a.endGesture();
      return;
    }
    if (this.detached) {
      a.disconnect(this.detached.id);
      return;
    }
    if (!this.anchor.reverse)
      this.ctx.ui.openPalette(p.screen, p.world, { ref: this.anchor.ref, type: this.anchor.port.type });
  }

  private isSameInput(to: PortRef): boolean {
    const into = this.ctx.edgesInto(to.node, to.port)[0];
    return into !== undefined && this.detached !== null && into.id === this.detached.id;
  }

  cancel(): void {
    this.target = null;
  }

  overlay(): ToolOverlay {
    const anchorPt = this.anchor.port.socket;
    const loose = this.target ? this.target.port.socket : this.cursorWorld;
    const valid = this.target ? this.problem() === null : null;
    return this.anchor.reverse
      ? { kind: 'wire', from: loose, to: anchorPt, type: this.anchor.port.type, reverse: true, valid }
      : { kind: 'wire', from: anchorPt, to: loose, type: this.anchor.port.type, reverse: false, valid };
  }

  /** The edge whose end was picked up (hidden while dragging). */
  get detachedEdge(): string | null {
    return this.detached?.id ?? null;
  }
}
