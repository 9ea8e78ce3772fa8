/**
 * The entries that open over the canvas, on the node they edit: a widget's typed value,
 * picker or menu (widgets/WidgetPopups.ts), and a node's inline rename over its header.
 */
import type { NodeInstance, Scope } from '../graph/types';
import type { EditorStore } from '../session/EditorStore';
import type { Point, Rect } from './geometry';
import type { WidgetLayout } from './layout';
import { nodeTitle } from './nodeStyle';
import type { Scene } from './scopes/Scene';
import { ROOT_PATH, type ScopePath } from './scopes/scopePath';
import { WidgetPopups } from './widgets/WidgetPopups';

/** What the popups use of the graph editor (Editor implements it). */
export interface PopupsHost {
  readonly store: EditorStore;
  readonly scene: Scene;
  /** A group node's header renames its group (scopes/GroupCommands.ts). */
  readonly groups: { renameFromHeader(node: NodeInstance, path: ScopePath, rect: Rect): boolean };
  readonly edits: { relabel(node: string, label: string, path: ScopePath): void };
  scopeOf(path: ScopePath): Scope;
  screenRectOf(rect: Rect, path: ScopePath): Rect;
}

export class NodePopups {
  private readonly popups: WidgetPopups;
  /** The graph the open popup edits. */
  private path: ScopePath = ROOT_PATH;

  constructor(
    parent: HTMLElement,
    private readonly host: PopupsHost,
  ) {
    this.popups = new WidgetPopups(parent, host.store, () => host.scopeOf(this.path));
  }

  /** Whether a popup is showing (the editor's shortcuts stand back). */
  get isOpen(): boolean {
    return this.popups.isOpen;
  }

  /** Opens the entry of a widget of a node of the graph at `path`, at the pointer. */
  editWidget(node: string, widget: WidgetLayout, path: ScopePath, screen: Point, component: number): void {
    this.path = path;
    this.popups.open(node, widget, this.host.screenRectOf(widget.rect, path), screen, component);
  }

  /** Inline rename over the node's header (a group node: its group's name); the type's title clears the label. */
  rename(id: string, path: ScopePath): void {
    const l = this.host.scene.layouts(path).get(id);
    if (!l) return;
    const r = this.host.screenRectOf(l.header, path);
    this.path = path;
    if (this.host.groups.renameFromHeader(l.node, path, r)) return;
    const typeTitle = () => nodeTitle(this.host.store.doc, { ...l.node, label: undefined });
    this.popups.textEntry({ x: r.x, y: r.y, w: Math.max(140, r.w), h: Math.max(22, r.h) }, l.title, (text) =>
      this.host.edits.relabel(id, text === typeTitle() ? '' : text, path),
    );
  }

  /** A one-line text entry over a screen rectangle (renames); `onTab` runs after Tab commits it. */
  textEntry(rect: Rect, value: string, commit: (text: string) => void, onTab?: () => void): void {
    this.popups.textEntry(rect, value, commit, onTab ? { onTab } : {});
  }

  dispose(): void {
    this.popups.dispose();
  }
}
