/**
 * The graph editor: a Canvas2D node graph with semantic zoom, live previews on every node,
 * DOM overlays for the palette, widgets and in-node code. It is a view over a
 * DocumentSession composed of parts, one concept each: the selection (NodeSelection), the
 * camera (ViewCamera), the frame pass (GraphPainter), the keys (EditorKeys), the pointer
 * tools (ToolInput, toolContext, NodeHover), the popups (NodePopups) and the edits
 * (NodeEdits, ClipboardCommands, scopes/GroupCommands). It changes the document only by
 * dispatching transactions.
 */
import { steerTowardCode } from './codeSteer';
import type { Diagnostic } from '../graph/diagnostic';
import type { Edge, GraphDocument, NodeInstance, PortRef, Scope } from '../graph/types';
import { ROOT } from '../graph/scopeGraph';
import type { DocumentSession, SessionChange } from '../session/DocumentSession';
import type { EditorStore } from '../session/EditorStore';
import type { NodeDiagnostics } from '../session/NodeDiagnostics';
import { cameraFromView, viewOf, zoomAt, type Camera } from './camera';
import type { ClipboardData } from './clipboard';
import { ClipboardCommands } from './ClipboardCommands';
import { CodeOverlay } from './CodeOverlay';
import { connectProblem } from './connectProblem';
import { PanLayer } from './draw/PanLayer';
import { EditorKeys } from './EditorKeys';
import type { Point, Rect } from './geometry';
import { GraphCanvas } from './GraphCanvas';
import { GraphPainter, PAN_REST_MS } from './GraphPainter';
import { hitTest, type Hit } from './hitTest';
import type { NodeLayout } from './layout';
import { NodeEdits } from './NodeEdits';
import { NodeHover } from './NodeHover';
import { NodeMenu } from './NodeMenu';
import { NodePopups } from './NodePopups';
import { openNodeMenu } from './nodeContextMenu';
import { errorsShownOn } from './nodeErrors';
import { NodeSelection } from './NodeSelection';
import { Palette } from './Palette';
import { openPaletteAt } from './paletteAt';
import type { PaletteEntry } from './paletteEntries';
import { Breadcrumb } from './scopes/Breadcrumb';
import { GroupCommands } from './scopes/GroupCommands';
import { hitScene, type SceneHit } from './scopes/hitScene';
import type { SavedNodesHost } from './scopes/savedNode';
import { Scene } from './scopes/Scene';
import { graphAtPath, ROOT_PATH, samePath, validPrefix, type ScopePath } from './scopes/scopePath';
import { ToolInput } from './ToolInput';
import type { ToolManager } from './tools/ToolManager';
import { ViewCamera } from './ViewCamera';

/** Options of an Editor. */
export interface EditorOptions {
  /** Status-bar messages. */
  readonly status?: (message: string, kind: 'info' | 'error') => void;
  /** Called when the selection changes (the inspector follows it); `path` is the graph the selection is in. */
  readonly onSelection?: (ids: readonly string[], active: string | null, path: readonly string[]) => void;
  /** Called when the view (camera) settles, to be saved with the document; `path` when inside groups. */
  readonly onView?: (view: { x: number; y: number; zoom: number; path?: readonly string[] }) => void;
  /** Called with clipboard nodes about to be pasted, before they reach the previews (the app holds back code from elsewhere). */
  readonly beforePaste?: (data: ClipboardData) => void;
}

export class Editor {
  readonly element: HTMLDivElement;
  readonly store: EditorStore;
  /** The document's errors, on every node (one owner: session/NodeDiagnostics.ts). */
  readonly diagnostics: NodeDiagnostics;
  /** Layouts of every graph and the camera arithmetic across nested groups. */
  readonly scene: Scene;
  readonly selected = new NodeSelection();
  readonly view: ViewCamera;
  readonly canvas: GraphCanvas;
  /** Pans move a picture on the compositor (draw/PanLayer.ts). */
  readonly panLayer: PanLayer;
  /**
   * How long the camera must stand still before a pan rests (the exact picture is drawn).
   * Tests of the pan layer lengthen it, so that a drag step a loaded machine stalls does not
   * end the pan they are checking.
   */
  panRestMs = PAN_REST_MS;
  readonly tools: ToolManager;
  /** Ctrl+G, Tab and the interface edits of groups. */
  readonly groups: GroupCommands;
  /** My nodes, when the host has them: the inspector and the context menu save groups there (null: no saving). */
  savedNodes: SavedNodesHost | null = null;
  /** Node edits, each one undo step. */
  readonly edits = new NodeEdits(this);
  /** Copy, paste, duplicate. */
  readonly clipboard = new ClipboardCommands(this, (data) => this.options.beforePaste?.(data));
  private readonly input: ToolInput;
  private readonly menu = new NodeMenu();
  private readonly painter: GraphPainter;
  private readonly keys: EditorKeys;
  private readonly hover: NodeHover;
  private readonly breadcrumb: Breadcrumb;
  private readonly palette: Palette;
  private readonly popups: NodePopups;
  private readonly code: CodeOverlay;
  private readonly unsubscribe: (() => void)[];
  private disposed = false;

  constructor(
    container: HTMLElement,
    readonly session: DocumentSession,
    private readonly options: EditorOptions = {},
  ) {
    const doc = session.doc;
    this.element = document.createElement('div');
    this.element.className = 'tg-editor';
    container.appendChild(this.element);
    this.store = session.store;
    this.diagnostics = session.diagnostics;
    this.scene = new Scene(doc);
    this.view = new ViewCamera(this.scene, cameraFromView(doc.view, 800, 600), {
      // the canvas sets the camera's size from its constructor, before the parts below exist
      moved: () => {
        (this.breadcrumb as Breadcrumb | undefined)?.show(this.store.doc, this.viewPath);
        (this.painter as GraphPainter | undefined)?.cameraMoved();
      },
      settled: (c) => this.options.onView?.(viewOf(c)),
    });
    this.groups = new GroupCommands(this);
    this.canvas = new GraphCanvas(
      this.element,
      {
        camera: () => this.camera,
        setCamera: (c) => this.setCamera(c),
        wheelZoom: (c, at, factor, pinch) => {
          const next = zoomAt(c, at, factor);
          // a pinch keeps the graph under the fingers; a wheel notch in reveals the code
          return pinch || factor <= 1 ? next : steerTowardCode(next, this.hitAtScreen(at), this.scene);
        },
        pointerDown: (p) => {
          this.keys.notePan();
          this.input.down(p);
        },
        pointerMove: (p) => this.input.move(p),
        pointerUp: (p) => this.input.up(p),
        pointerCancel: () => this.tools.cancel(),
        pointerLeave: () => this.hover.hide(),
        draw: (c2d, dpr) => this.painter.draw(c2d, dpr),
        cursor: () => this.tools.cursor,
      },
      session.raster,
    );
    this.panLayer = new PanLayer(this.canvas.element, this.canvas.raster);
    this.palette = new Palette(this.element);
    this.popups = new NodePopups(this.element, this);
    this.hover = new NodeHover(this.element, this, session.previews);
    this.input = new ToolInput(this, {
      openPalette: (screen, world, from) => this.openPalette(screen, world, from),
      editWidget: (node, widget, screen, component = 0) =>
        this.popups.editWidget(node, widget, this.toolPath, screen, component),
      hover: (hit, screen) => this.hover.update(hit, screen),
      notify: (message, kind) => this.notify(message, kind),
    });
    this.tools = this.input.tools;
    this.code = new CodeOverlay(this.element, {
      setCode: (path, node, code) =>
        this.store.dispatch({ ops: [{ kind: 'setCode', scope: this.scopeOf(path), node, code }], label: 'Edit code' }),
      convert: (path, node) => this.edits.convertToCode(node, path),
      nodeAt: (path, node) => graphAtPath(this.store.doc, path)?.nodes.find((n) => n.id === node),
      undo: () => this.undo(),
      redo: () => this.redo(),
      wheel: (e) => this.canvas.element.dispatchEvent(new WheelEvent('wheel', e)),
    });
    const { canvas, panLayer, code, diagnostics, tools, selected: selection, hover } = this;
    const previews = session.previews;
    this.painter = new GraphPainter(this, { canvas, panLayer, code, previews, diagnostics, tools, selection, hover });
    this.unsubscribe = [session.onChange((change) => this.onDocument(change)), this.painter.listen()];
    this.breadcrumb = new Breadcrumb(this.element, (path) => this.groups.goTo(path));
    this.keys = new EditorKeys(this);
    this.canvas.element.addEventListener('dragover', (e) => e.preventDefault());
    this.canvas.element.addEventListener('contextmenu', (e) => this.openNodeMenu(e.clientX, e.clientY));
    if (!doc.view) requestAnimationFrame(() => this.view.frameAll(false));
  }

  get doc(): GraphDocument {
    return this.store.doc;
  }

  get camera(): Camera {
    return this.view.current;
  }

  get selection(): ReadonlySet<string> {
    return this.selected.ids;
  }

  get active(): string | null {
    return this.selected.active;
  }

  /** The graph the selection is in (group instance ids from the root). */
  get selectionPath(): ScopePath {
    return this.selected.path;
  }

  /** The graph the camera is in: [] at the root, else the group instance path (what the breadcrumb shows). */
  get viewPath(): ScopePath {
    return this.view.path;
  }

  /** The graph a tool works in (under the pointer when none is active). */
  get toolPath(): ScopePath {
    return this.input.path;
  }

  /** Layouts of the root graph's nodes (tests and the app read node geometry). */
  get layouts(): ReadonlyMap<string, NodeLayout> {
    return this.scene.layouts(ROOT_PATH);
  }

  /** Layouts of the nodes of the graph at a group path, in that graph's units. */
  layoutsAt(path: ScopePath): ReadonlyMap<string, NodeLayout> {
    return this.scene.layouts(path);
  }

  /** The document scope of the graph at a path (the root when the path names nothing). */
  scopeOf(path: ScopePath): Scope {
    return graphAtPath(this.store.doc, path)?.scope ?? ROOT;
  }

  /** The nodes and edges of the graph at a path. */
  graphAt(path: ScopePath): { readonly nodes: readonly NodeInstance[]; readonly edges: readonly Edge[] } {
    return graphAtPath(this.store.doc, path) ?? { nodes: [], edges: [] };
  }

  /** Errors shown on a node of the graph at `path` (nodeErrors.ts). */
  errorsOf(node: string, path: ScopePath = ROOT_PATH): readonly Diagnostic[] {
    return errorsShownOn(this.diagnostics, node, path);
  }

  /** Every node-attached error (the status bar counts them). */
  allErrors(): Diagnostic[] {
    return this.diagnostics.all();
  }

  setCamera(c: Camera): void {
    this.view.set(c);
  }

  /** Selects nodes of the graph at `path` (the root graph by default). */
  setSelection(ids: Iterable<string>, active?: string | null, path: ScopePath = ROOT_PATH): void {
    if (this.selected.set(ids, active, path))
      this.options.onSelection?.([...this.selected.ids], this.selected.active, path);
    this.redraw();
  }

  /** Draws again because what is drawn changed (not just the camera). */
  redraw(): void {
    this.painter.redraw();
  }

  /** Replaces the document (open, example, restore): fresh undo history, view from the file. */
  load(doc: GraphDocument, view = doc.view): void {
    this.store.load(doc);
    this.setSelection([]);
    this.input.clear();
    if (view) this.setCamera(cameraFromView(view, this.camera.width, this.camera.height));
    else this.view.frameAll(false);
  }

  /** The session's change reaches the view: follow it (groups gone, selection, code editors) and draw again. */
  private onDocument({ doc }: SessionChange): void {
    // a group the view is in went away (undo of Ctrl+G, a delete): the same picture, in the graph that is left
    const kept = validPrefix(doc, this.viewPath);
    if (!samePath(kept, this.viewPath)) this.view.moveInto(kept);
    this.scene.setDoc(doc);
    const selection = this.selected.keptIn(doc);
    if (selection) this.setSelection(selection.ids, undefined, selection.path);
    this.input.follow(doc);
    if (!samePath(validPrefix(doc, this.viewPath), this.viewPath)) this.setCamera(this.camera);
    this.code.sync();
    this.breadcrumb.show(doc, this.viewPath);
    this.redraw();
  }

  /** Node ids of the graph at `path` in drawing order (the selection on top). */
  drawOrder(path: ScopePath = ROOT_PATH): string[] {
    const ids = this.graphAt(path).nodes.map((n) => n.id);
    return this.selected.drawOrder(ids, path);
  }

  /** Screen rectangle of a world rectangle of the graph at `path`. */
  screenRectOf(rect: Rect, path: ScopePath): Rect {
    const t = this.scene.screenTransform(this.camera, path);
    return { x: rect.x * t.zoom + t.x, y: rect.y * t.zoom + t.y, w: rect.w * t.zoom, h: rect.h * t.zoom };
  }

  hitAt(world: Point, path: ScopePath = ROOT_PATH): Hit {
    const zoom = this.scene.screenTransform(this.camera, path).zoom;
    return hitTest(this.scene.layouts(path), this.drawOrder(path), this.graphAt(path).edges, world, zoom);
  }

  /** What is under a screen point at any depth: the graph's path, the hit and the point in its units. */
  hitAtScreen(screen: Point): SceneHit {
    return hitScene(this.scene, this.camera, screen, {
      order: (p) => this.drawOrder(p),
      edges: (p) => this.graphAt(p).edges,
    });
  }

  /** The graph under a screen point (where a new or pasted node goes). */
  pathAt(screen: Point): ScopePath {
    return this.hitAtScreen(screen).path;
  }

  /** Why a wire from `from` to `to` (in the graph at `path`) is not allowed, or null. */
  connectProblem(from: PortRef, to: PortRef, path: ScopePath = ROOT_PATH): string | null {
    return connectProblem(this.scene.layouts(path), this.graphAt(path).edges, from, to);
  }

  /** Opens the palette at a screen point (the pointer by default): paletteAt.ts. */
  openPalette(screen?: Point, world?: Point, from?: { ref: PortRef; type: string }): void {
    openPaletteAt(this, this.palette, screen, world, from);
  }

  /** Whether a DOM overlay that takes the keys itself is open (the palette, a widget's entry). */
  get overlayOpen(): boolean {
    return this.palette.open || this.popups.isOpen;
  }

  undo(): void {
    this.code.flush();
    if (!this.store.undo()) this.notify('Nothing to undo', 'info');
  }

  redo(): void {
    if (!this.store.redo()) this.notify('Nothing to redo', 'info');
  }

  /** The context menu of the node under a page point (nodeContextMenu.ts); false over empty canvas. */
  openNodeMenu(clientX: number, clientY: number): boolean {
    return openNodeMenu(this, this.menu, clientX, clientY);
  }

  /** Inline rename over the node's header (a group node: its group's name). */
  renameNode(id: string, path: ScopePath = this.selectionPath): void {
    this.popups.rename(id, path);
  }

  /** A one-line text entry over a screen rectangle (a group's name); `onTab` runs after Tab commits it. */
  textEntry(rect: Rect, value: string, commit: (text: string) => void, onTab?: () => void): void {
    this.popups.textEntry(rect, value, commit, onTab);
  }

  animateTo(target: Camera, animate: boolean, ms?: number): void {
    this.view.animateTo(target, animate, ms);
  }

  /** Frames the selected nodes (numpad . / F). */
  frameSelection(animate = true): void {
    this.view.frameNodes(this.selected.ids, this.selected.path, animate);
  }

  /** Selects every node of the graph in view (the A key, Edit > Select all). */
  selectAll(): void {
    const ids = this.graphAt(this.viewPath).nodes.map((n) => n.id);
    this.setSelection(ids, undefined, this.viewPath);
  }

  /** Escape: cancels the gesture of the active tool, else clears the selection. */
  cancel(): void {
    if (this.tools.active) this.tools.cancel();
    else this.setSelection([]);
  }

  /** Entries the palette lists beyond the library (the app's saved groups, "My nodes"). */
  setSavedEntries(entries: () => readonly PaletteEntry[]): void {
    this.palette.setExtraEntries(entries);
  }

  /** Moves the selected nodes with the pointer until a click places them (Escape puts them back); only while the pointer is on the canvas. */
  grab(): void {
    if (this.canvas.pointerInside) this.input.grab(this.canvas.pointer);
  }

  /** A status-bar message (group commands report through it). */
  notify(message: string, kind: 'info' | 'error'): void {
    this.options.status?.(message, kind);
  }

  /** Removes the editor: its elements, window and document listeners, observers, timers and animations. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.keys.dispose();
    for (const off of this.unsubscribe) off();
    this.view.dispose();
    this.painter.dispose();
    this.panLayer.dispose();
    this.menu.close();
    this.popups.dispose();
    this.palette.dispose();
    this.code.dispose();
    this.canvas.dispose();
    this.element.remove();
  }
}
