/**
 * The canvas's pointer input, handed to the pointer tools (tools/ToolManager.ts) in the
 * units of the graph they work in: the one under the pointer when a press starts, kept
 * until the tool is done, so a drag that leaves a group's frame goes on in that group.
 */
import type { GraphDocument } from '../graph/types';
import type { Point } from './geometry';
import type { SceneHit } from './scopes/hitScene';
import { samePath, validPrefix, type ScopePath } from './scopes/scopePath';
import { toolContext, type ToolHost } from './toolContext';
import type { EditorUi, ToolPointer } from './tools/Tool';
import { PanTool } from './tools/PanTool';
import { ToolManager } from './tools/ToolManager';

/** What the input uses of the graph editor (Editor implements it). */
export interface InputHost extends ToolHost {
  readonly viewPath: ScopePath;
  readonly groups: { open(id: string, path: ScopePath): boolean };
  readonly edits: { convertToCode(id: string, path: ScopePath): void };
  hitAtScreen(screen: Point): SceneHit;
  renameNode(id: string, path: ScopePath): void;
}

export class ToolInput {
  readonly tools: ToolManager;
  private hit: SceneHit | null = null;

  constructor(
    private readonly host: InputHost,
    ui: EditorUi,
  ) {
    this.tools = new ToolManager(toolContext(host, ui), {
      renameNode: (n) => host.renameNode(n, this.path),
      convertToCode: (n) => host.edits.convertToCode(n, this.path),
      openNode: (n) => host.groups.open(n, this.path),
    });
  }

  /** The graph a tool works in (under the pointer when none is active; the view's before the pointer moved). */
  get path(): ScopePath {
    return this.hit?.path ?? this.host.viewPath;
  }

  down(p: ToolPointer): void {
    // a press that ends a grab stays in the grab's graph
    this.tools.down(this.local(p, !this.tools.active));
  }

  /** Starts moving the selection with the pointer at `screen` (ToolManager.grab). */
  grab(screen: Point): void {
    if (this.tools.active) return;
    const p: ToolPointer = {
      screen,
      world: screen,
      button: 0,
      shift: false,
      ctrl: false,
      alt: false,
      time: performance.now(),
    };
    // in the selection's graph, not the one under the pointer
    this.hit = { ...this.host.hitAtScreen(screen), path: this.host.selected.path };
    this.tools.grab(this.local(p, false));
  }

  move(p: ToolPointer): void {
    this.tools.move(this.local(p, !this.tools.active));
    // a pan moves the camera (a frame of its own); other tools change what is drawn
    if (this.tools.active && !(this.tools.active instanceof PanTool)) this.host.redraw();
  }

  up(p: ToolPointer): void {
    this.tools.up(this.local(p, false));
  }

  /** Forgets the graph (a new document). */
  clear(): void {
    this.hit = null;
  }

  /** Forgets the graph when it is gone from `doc` and no tool holds it. */
  follow(doc: GraphDocument): void {
    if (this.hit && !this.tools.active && !samePath(validPrefix(doc, this.hit.path), this.hit.path)) this.hit = null;
  }

  /** A canvas pointer in the units of the graph under it (`retarget`: pick that graph again) or of the tool's graph. */
  private local(p: ToolPointer, retarget: boolean): ToolPointer {
    if (retarget || !this.hit) this.hit = this.host.hitAtScreen(p.screen);
    const t = this.host.scene.screenTransform(this.host.camera, this.hit.path);
    return { ...p, world: { x: (p.screen.x - t.x) / t.zoom, y: (p.screen.y - t.y) / t.zoom } };
  }
}
