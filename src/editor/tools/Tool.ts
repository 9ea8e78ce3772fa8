/**
 * Pointer tools as small state machines. The tool manager routes a pointer-down to the
 * tool that owns it (pan, box select, drag nodes, drag wire, drag a slider); that tool
 * then receives the moves and the release, and says when it is done. Tools change the
 * graph only through EditorActions (transactions), so they are tested without a browser.
 */
import type { PortRef } from '../../graph/types';
import type { Camera } from '../camera';
import type { Point } from '../geometry';
import type { Hit } from '../hitTest';
import type { NodeLayout, PortLayout, WidgetLayout } from '../layout';
import type { ParamValue } from '../../graph/types';

/** A pointer event as tools see it. */
export interface ToolPointer {
  /** CSS px from the canvas' top-left. */
  readonly screen: Point;
  readonly world: Point;
  /** 0 left, 1 middle, 2 right. */
  readonly button: number;
  readonly shift: boolean;
  readonly ctrl: boolean;
  readonly alt: boolean;
  /** Milliseconds, for double-click detection. */
  readonly time: number;
}

/** Graph changes the tools ask for; each call is one transaction. */
export interface EditorActions {
  /** Starts a gesture: everything until endGesture is one undo step (history mark). */
  beginGesture(): void;
  /** Ends the gesture, squashing its transactions into one undo step. */
  endGesture(): void;
  /** Abandons the gesture, restoring the document as it was at beginGesture (history bail). */
  cancelGesture(): void;
  /** Sets node positions (world units, top-left corner). */
  setPositions(positions: ReadonlyMap<string, readonly [number, number]>): void;
  /** Connects an output to an input, replacing the input's existing edge. */
  connect(from: PortRef, to: PortRef): void;
  /** Removes an edge. */
  disconnect(edgeId: string): void;
  /** Sets a parameter (unconnected input) value. */
  setParam(node: string, param: string, value: ParamValue): void;
  /** Sets a structural setting. */
  setSetting(node: string, name: string, value: string): void;
}

/** User-interface requests a tool may make (DOM overlays). */
export interface EditorUi {
  /** Opens the palette at a screen point; with `from`, lists only nodes that can take that output and connects the one chosen. */
  openPalette(screen: Point, world: Point, from?: { ref: PortRef; type: PortLayout['type'] }): void;
  /** Opens typed entry (or the picker) for a widget. */
  editWidget(node: string, widget: WidgetLayout, screen: Point, component?: number): void;
  /** Shows the value under the cursor of a node's preview (null hides it). */
  hover(hit: Hit, screen: Point): void;
  /** A status-bar message: why a gesture did nothing, say. */
  notify(message: string, kind: 'info' | 'error'): void;
}

/** What a tool can read and do. */
export interface ToolContext {
  camera(): Camera;
  setCamera(c: Camera): void;
  layouts(): ReadonlyMap<string, NodeLayout>;
  hit(world: Point): Hit;
  selection(): ReadonlySet<string>;
  setSelection(ids: Iterable<string>, active?: string | null): void;
  readonly actions: EditorActions;
  readonly ui: EditorUi;
  /** The node list the edges refer to (to find existing edges into an input). */
  edgesInto(node: string, port: string): readonly { id: string; from: PortRef }[];
  /** Why `from` cannot feed `to` (type mismatch, a cycle, the same node), or null when it can. */
  connectProblem(from: PortRef, to: PortRef): string | null;
  redraw(): void;
}

/** Live drawing state a tool shows (wire being dragged, selection box). */
export type ToolOverlay =
  | {
      readonly kind: 'wire';
      readonly from: Point;
      readonly to: Point;
      readonly type: PortLayout['type'];
      readonly reverse: boolean;
      readonly valid: boolean | null;
    }
  | { readonly kind: 'box'; readonly a: Point; readonly b: Point }
  | null;

/** A tool that owns the pointer from press to release. */
export interface Tool {
  move(p: ToolPointer): void;
  /** Returns nothing; the manager drops the tool after up() or cancel(). */
  up(p: ToolPointer): void;
  /** Escape or a lost pointer: undo what the gesture did. */
  cancel(): void;
  overlay(): ToolOverlay;
  readonly cursor: string;
}

/** Pointer travel (screen px) before a press becomes a drag. */
export const DRAG_THRESHOLD_PX = 3;
