/**
 * The idle state of the pointer state machine: decides which tool a press starts, from
 * the button, the modifiers and what is under the pointer, then feeds that tool until
 * release. Also recognises double-clicks (empty space: palette; header: rename).
 */
import { BoxSelectTool } from './BoxSelectTool';
import { DragNodesTool } from './DragNodesTool';
import { PanTool } from './PanTool';
import type { Tool, ToolContext, ToolOverlay, ToolPointer } from './Tool';
import { WidgetTool } from './WidgetTool';
import { WireTool } from './WireTool';

const DOUBLE_CLICK_MS = 350;
const DOUBLE_CLICK_PX = 6;

/** Extra UI a double-click asks for. */
export interface ToolManagerHooks {
  /** Double-click on a node header: rename the node. */
  renameNode(node: string): void;
  /** The "edit as code" button of a library node: convert it into an editable code node. */
  convertToCode(node: string): void;
  /** Double-click on a node's body: true when it did something (a group node zooms in). */
  openNode?(node: string): boolean;
}

export class ToolManager {
  private tool: Tool | null = null;
  /** The tool is a grab: it runs with no button held, and a press ends it. */
  private grabbing = false;
  private lastClick: { time: number; x: number; y: number; kind: string; node: string | null } | null = null;
  /** True while the space bar is held: any left drag pans (Blender, Photoshop). */
  spaceHeld = false;

  constructor(
    private readonly ctx: ToolContext,
    private readonly hooks: ToolManagerHooks,
  ) {}

  /** The active tool, if a pointer is down. */
  get active(): Tool | null {
    return this.tool;
  }

  /**
   * Moves the selected nodes with the pointer, no button held (Blender's G, and Shift+D
   * after the copy): a click places them, Escape puts them back. One undo step.
   */
  grab(p: ToolPointer): void {
    if (this.tool || this.ctx.selection().size === 0) return;
    this.tool = new DragNodesTool(this.ctx, p, undefined, true);
    this.grabbing = true;
  }

  down(p: ToolPointer): void {
    if (this.grabbing) {
      // the press that places a grab: its release then finds no tool
      this.grabbing = false;
      this.up(p);
      return;
    }
    if (this.tool) return;
    const hit = this.ctx.hit(p.world);
    const double = this.isDoubleClick(p, hit.kind, 'node' in hit ? hit.node : null);
    if (p.button === 1 || (p.button === 0 && this.spaceHeld)) {
      this.tool = new PanTool(this.ctx, p);
      return;
    }
    if (p.button !== 0) return;
    switch (hit.kind) {
      case 'empty':
      case 'wire':
        if (double) {
          this.ctx.ui.openPalette(p.screen, p.world);
          return;
        }
        this.tool =
          p.shift || p.ctrl
            ? new BoxSelectTool(this.ctx, p, p.shift)
            : new PanTool(this.ctx, p, () => this.ctx.setSelection([]));
        return;
      case 'socket':
        this.tool = new WireTool(this.ctx, p, hit.node, hit.port);
        return;
      case 'convert':
        this.hooks.convertToCode(hit.node);
        return;
      case 'widget':
        this.pressNode(hit.node, p, false);
        this.tool = new WidgetTool(this.ctx, p, hit.node, hit.widget);
        return;
      default:
        if (double && hit.kind === 'header') {
          this.hooks.renameNode(hit.node);
          return;
        }
        if (double && (hit.kind === 'node' || hit.kind === 'preview') && this.hooks.openNode?.(hit.node)) return;
        this.tool = this.pressNode(hit.node, p, true);
    }
  }

  /** Selection on pressing a node (Blender): a press keeps a selection the node is in, so the drag moves all of it. */
  private pressNode(node: string, p: ToolPointer, drag: boolean): Tool | null {
    const sel = this.ctx.selection();
    const wasSelected = sel.has(node);
    if (p.shift) {
      if (!wasSelected) this.ctx.setSelection([...sel, node], node);
    } else if (!wasSelected) this.ctx.setSelection([node], node);
    if (!drag) return null;
    return new DragNodesTool(this.ctx, p, () => {
      // a click (no drag): shift toggles, plain click selects only this node
      if (p.shift && wasSelected) this.ctx.setSelection([...this.ctx.selection()].filter((id) => id !== node));
      else if (!p.shift) this.ctx.setSelection([node], node);
      else this.ctx.setSelection(this.ctx.selection(), node);
    });
  }

  move(p: ToolPointer): void {
    if (this.tool) this.tool.move(p);
    else this.ctx.ui.hover(this.ctx.hit(p.world), p.screen);
  }

  up(p: ToolPointer): void {
    if (this.grabbing) return; // a release left over from the key press's click: the grab goes on
    const t = this.tool;
    this.tool = null;
    t?.up(p);
    this.ctx.redraw();
  }

  /** Escape or pointer lost: the active tool undoes its gesture. */
  cancel(): void {
    const t = this.tool;
    this.tool = null;
    this.grabbing = false;
    t?.cancel();
    this.ctx.redraw();
  }

  overlay(): ToolOverlay {
    return this.tool?.overlay() ?? null;
  }

  get cursor(): string {
    return this.tool?.cursor ?? (this.spaceHeld ? 'grab' : 'default');
  }

  private isDoubleClick(p: ToolPointer, kind: string, node: string | null): boolean {
    const last = this.lastClick;
    this.lastClick = { time: p.time, x: p.screen.x, y: p.screen.y, kind, node };
    const hit =
      last !== null &&
      p.time - last.time < DOUBLE_CLICK_MS &&
      Math.hypot(p.screen.x - last.x, p.screen.y - last.y) < DOUBLE_CLICK_PX &&
      last.kind === kind &&
      last.node === node;
    if (hit) this.lastClick = null;
    return hit;
  }
}
