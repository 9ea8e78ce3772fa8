/**
 * The graph editor: a Canvas2D node graph with semantic zoom, live previews on every
 * node, DOM overlays for the palette, widgets and in-node code. It changes the document
 * only by dispatching transactions through its EditorStore.
 */
import { ROOT } from '../graph/scopeGraph';
import type { Diagnostic } from '../graph/diagnostic';
import type { Operation } from '../graph/operation';
import type { GraphDocument, NodeInstance, ParamValue, PortRef, Scope } from '../graph/types';
import { CODE_TYPE } from '../graph/types';
import { newId } from '../graph/newId';
import { previewKey, type PreviewRequest, type PreviewService } from '../render/preview/PreviewService';
import {
  cameraFromView,
  frameRect,
  lerpCamera,
  screenToWorld,
  viewOf,
  visibleWorld,
  zoomAt,
  type Camera,
} from './camera';
import type { ClipboardData } from './clipboard';
import { CodeOverlay } from './CodeOverlay';
import { nodeKey } from '../graph/nodeKey';
import type { NodeDiagnostics } from '../session/NodeDiagnostics';
import { drawScene, type ShownNode } from './draw/drawScene';
import { PanLayer } from './draw/PanLayer';
import { PanTool } from './tools/PanTool';
import { editorActions } from './editorActions';
import type { EditorStore } from '../session/EditorStore';
import type { DocumentSession, SessionChange } from '../session/DocumentSession';
import { contains, intersects, union, type Point } from './geometry';
import { GraphCanvas } from './GraphCanvas';
import { hitTest, type Hit } from './hitTest';
import { NODE_WIDTH, type NodeLayout, type WidgetLayout } from './layout';
import { Palette } from './Palette';
import type { PaletteEntry } from './paletteEntries';
import { detailAlpha } from './semanticZoom';
import { ToolManager } from './tools/ToolManager';
import type { EditorActions, EditorUi, ToolContext, ToolPointer } from './tools/Tool';
import { WireTool } from './tools/WireTool';
import { WidgetPopups } from './widgets/WidgetPopups';
import { HoverReadout } from './HoverReadout';
import { portMeaning } from './componentLabels';
import { NodeMenu } from './NodeMenu';
import { connectProblem } from './connectProblem';
import { ClipboardCommands } from './ClipboardCommands';
import { openNodeMenu } from './nodeContextMenu';
import { commandForKey } from './commands/command';
import { EDITOR_COMMANDS } from './commands/editorCommands';
import type { SavedNodesHost } from './scopes/savedNode';
import { toCodeNode } from './codeConversion';
import { nodeTitle } from './nodeStyle';
import { shownPreviewRect } from './shownPreviewRect';
import { Scene } from './scopes/Scene';
import { hitScene, type SceneHit } from './scopes/hitScene';
import { graphAtPath, ROOT_PATH, samePath, validPrefix, type ScopePath } from './scopes/scopePath';
import { Breadcrumb } from './scopes/Breadcrumb';
import { GroupCommands } from './scopes/GroupCommands';
import type { Edge } from '../graph/types';

/** How long after the last copied pan frame the picture is drawn again exactly (ms). */
const PAN_REST_MS = 250;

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
  readonly canvas: GraphCanvas;
  private cam: Camera;
  private sel = new Set<string>();
  private activeId: string | null = null;
  /** Layouts of every graph and the camera arithmetic across nested groups. */
  readonly scene: Scene;
  /** The graph the selection is in. */
  private selPath: ScopePath = ROOT_PATH;
  /** The graph under the pointer, or the one the active tool works in, and how it is on screen. */
  private toolHit: SceneHit | null = null;
  private popupPath: ScopePath = ROOT_PATH;
  private shownNodes: ShownNode[] = [];
  private readonly breadcrumb: Breadcrumb;
  /** Ctrl+G, Tab and the interface edits of groups. */
  readonly groups: GroupCommands;
  /** My nodes, when the host has them: the inspector and the context menu save groups there (null: no saving). */
  savedNodes: SavedNodesHost | null = null;
  private readonly tools: ToolManager;
  private readonly palette: Palette;
  private readonly popups: WidgetPopups;
  private readonly code: CodeOverlay;
  private readonly readout: HoverReadout;
  private readonly menu = new NodeMenu();
  /** Pans move a picture on the compositor (draw/PanLayer.ts); `contentVersion` bumps whenever what is drawn changes. */
  readonly panLayer: PanLayer;
  private contentVersion = 0;
  private panRest: ReturnType<typeof setTimeout> | null = null;
  /**
   * How long the camera must stand still before a pan rests (the exact picture is drawn).
   * Tests of the pan layer lengthen it, so that a drag step a loaded machine stalls does not
   * end the pan they are checking.
   */
  panRestMs = PAN_REST_MS;
  private exactFrame = false;
  private readonly previews: PreviewService | null;
  /** The document's errors, on every node (one owner: session/NodeDiagnostics.ts). */
  readonly diagnostics: NodeDiagnostics;
  private shown: string[] = [];
  private hot: { node: string; widget: string } | null = null;
  private spaceUsed = false;
  private animation: number | null = null;
  private viewTimer: ReturnType<typeof setTimeout> | null = null;
  private readonly clipboard = new ClipboardCommands(this);
  // ---- embedding (createEditor, src/embed): teardown and key routing between editors ----
  /** The editor that gets keys typed with nothing focused: the last one pointed at (several editors on a page). */
  private static lastUsed: Editor | null = null;
  private readonly onWindowKeyDown = (e: KeyboardEvent) => this.onKeyDown(e);
  private readonly onWindowKeyUp = (e: KeyboardEvent) => this.onKeyUp(e);
  private readonly markUsed = () => (Editor.lastUsed = this);
  private unsubscribePreviews: (() => void) | null = null;
  private readonly unsubscribeSession: () => void;
  private readonly unsubscribeDiagnostics: () => void;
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
    this.scene = new Scene(doc);
    this.previews = session.previews;
    this.diagnostics = session.diagnostics;
    this.cam = cameraFromView(doc.view, 800, 600);
    const ctx = this.toolContext();
    this.tools = new ToolManager(ctx, {
      renameNode: (n) => this.renameNode(n, this.toolPath),
      convertToCode: (n) => this.convertToCode(n, this.toolPath),
      openNode: (n) => this.openGroup(n, this.toolPath),
    });
    this.groups = new GroupCommands(this);
    this.canvas = new GraphCanvas(
      this.element,
      {
        camera: () => this.cam,
        setCamera: (c) => this.setCamera(c),
        pointerDown: (p) => {
          if (this.tools.spaceHeld) this.spaceUsed = true;
          this.tools.down(this.localPointer(p, true));
        },
        pointerMove: (p) => {
          this.tools.move(this.localPointer(p, !this.tools.active));
          // a pan moves the camera (a frame of its own); other tools change what is drawn
          if (this.tools.active && !(this.tools.active instanceof PanTool)) this.redraw();
        },
        pointerUp: (p) => this.tools.up(this.localPointer(p, false)),
        pointerCancel: () => this.tools.cancel(),
        pointerLeave: () => this.readout.hide(),
        draw: (c2d, dpr) => this.draw(c2d, dpr),
        cursor: () => this.tools.cursor,
      },
      session.raster,
    );
    this.panLayer = new PanLayer(this.canvas.element, this.canvas.raster);
    this.palette = new Palette(this.element);
    this.popups = new WidgetPopups(this.element, this.store, () => this.scopeOf(this.popupPath));
    this.readout = new HoverReadout(this.element);
    this.code = new CodeOverlay(this.element, {
      setCode: (path, node, code) =>
        this.store.dispatch({ ops: [{ kind: 'setCode', scope: this.scopeOf(path), node, code }], label: 'Edit code' }),
      convert: (path, node) => this.convertToCode(node, path),
      nodeAt: (path, node) => graphAtPath(this.store.doc, path)?.nodes.find((n) => n.id === node),
      undo: () => this.undo(),
      redo: () => this.redo(),
      wheel: (e) => this.canvas.element.dispatchEvent(new WheelEvent('wheel', e)),
    });
    this.unsubscribeSession = session.onChange((change) => this.onDocument(change));
    this.unsubscribeDiagnostics = this.diagnostics.onChange((source) => {
      this.code.setDiagnostics((path, node) => this.diagnostics.errorsOf(path, node));
      // the previews' errors come with pictures, which the previews' listener below draws
      if (source === 'compile') this.redraw();
    });
    this.unsubscribePreviews =
      this.previews?.onChange((keys) => {
        this.diagnostics.previewsChanged();
        // mid-pan, a preview that lands is drawn again in the pan layer's tiles under its node, not
        // the whole layer; while the pan rests, the graph canvas is drawn exactly, keeping the layer
        const landed = new Set(keys);
        if (!this.panLayer.invalidate((s) => landed.has(previewKey(s.path, s.id)))) this.redraw();
        else if (!this.panLayer.showing) this.drawExact();
      }) ?? null;
    this.breadcrumb = new Breadcrumb(this.element, (path) => this.groups.goTo(path));
    this.listenKeys();
    this.canvas.element.addEventListener('dragover', (e) => e.preventDefault());
    this.canvas.element.addEventListener('contextmenu', (e) => this.openNodeMenu(e.clientX, e.clientY));
    if (!doc.view) requestAnimationFrame(() => this.frameAll(false));
  }

  // ---- state ---------------------------------------------------------------------------

  get doc(): GraphDocument {
    return this.store.doc;
  }

  get camera(): Camera {
    return this.cam;
  }

  get selection(): ReadonlySet<string> {
    return this.sel;
  }

  get active(): string | null {
    return this.activeId;
  }

  /** Layouts of the root graph's nodes (tests and the app read node geometry). */
  get layouts(): ReadonlyMap<string, NodeLayout> {
    return this.scene.layouts(ROOT_PATH);
  }

  /** Layouts of the nodes of the graph at a group path, in that graph's units. */
  layoutsAt(path: ScopePath): ReadonlyMap<string, NodeLayout> {
    return this.scene.layouts(path);
  }

  /** The graph the selection is in (group instance ids from the root). */
  get selectionPath(): ScopePath {
    return this.selPath;
  }

  /** The graph the camera is in: [] at the root, else the group instance path (what the breadcrumb shows). */
  get viewPath(): ScopePath {
    return this.cam.path ?? ROOT_PATH;
  }

  /** The graph a tool works in (under the pointer when none is active). */
  private get toolPath(): ScopePath {
    return this.toolHit?.path ?? this.viewPath;
  }

  /** The document scope of the graph at a path (the root when the path names nothing). */
  scopeOf(path: ScopePath): Scope {
    return graphAtPath(this.store.doc, path)?.scope ?? ROOT;
  }

  /** The nodes and edges of the graph at a path. */
  graphAt(path: ScopePath): { readonly nodes: readonly NodeInstance[]; readonly edges: readonly Edge[] } {
    return graphAtPath(this.store.doc, path) ?? { nodes: [], edges: [] };
  }

  /** Errors shown on a node (of the graph at `path`): the compiler's and the GLSL driver's, and a group's of the nodes inside. */
  errorsOf(node: string, path: ScopePath = ROOT_PATH): readonly Diagnostic[] {
    const own = this.diagnostics.errorsOf(path, node);
    const d = this.diagnostics.firstInside([...path, node]);
    if (!d) return own;
    return [
      ...own,
      {
        severity: 'error',
        code: 'inside-group',
        message: `inside the group, node "${d.node ?? ''}": ${d.message}`,
        ...(d.node !== undefined ? { node: d.node } : {}),
      },
    ];
  }

  /** Every node-attached error (the status bar counts them). */
  allErrors(): Diagnostic[] {
    return this.diagnostics.all();
  }

  /** Moves the camera; it is then expressed in the deepest group it is inside (the picture does not change). */
  setCamera(c: Camera): void {
    this.cam = (this.scene as Scene | undefined)?.normalize(c) ?? c;
    this.breadcrumb?.show(this.store.doc, this.viewPath);
    // a new camera alone is a new frame, not new content: a pan can copy the last picture (PanLayer)
    (this.canvas as GraphCanvas | undefined)?.requestFrame();
    if (this.panRest) this.armPanRest();
    if (this.viewTimer) clearTimeout(this.viewTimer);
    this.viewTimer = setTimeout(() => this.options.onView?.(viewOf(this.cam)), 400);
  }

  /** Selects nodes of the graph at `path` (the root graph by default). */
  setSelection(ids: Iterable<string>, active?: string | null, path: ScopePath = ROOT_PATH): void {
    const next = new Set(ids);
    const samePlace = samePath(path, this.selPath);
    const act =
      active !== undefined
        ? active
        : samePlace && next.has(this.activeId ?? '')
          ? this.activeId
          : ([...next].at(-1) ?? null);
    const same =
      samePlace && next.size === this.sel.size && [...next].every((id) => this.sel.has(id)) && act === this.activeId;
    this.sel = next;
    this.activeId = act;
    this.selPath = path;
    if (!same) this.options.onSelection?.([...next], act, path);
    this.redraw();
  }

  /** Draws again because what is drawn changed (not just the camera). */
  redraw(): void {
    this.contentVersion++;
    // the canvas reports its size from its constructor, before this.canvas is assigned
    (this.canvas as GraphCanvas | undefined)?.requestFrame();
  }

  /** Replaces the document (open, example, restore): fresh undo history, view from the file. */
  load(doc: GraphDocument, view = doc.view): void {
    this.store.load(doc);
    this.setSelection([]);
    this.toolHit = null;
    if (view) this.setCamera(cameraFromView(view, this.cam.width, this.cam.height));
    else this.frameAll(false);
  }

  /** The session's change reaches the view: follow it (groups gone, selection, code editors) and draw again. */
  private onDocument({ doc }: SessionChange): void {
    // a group the view is in went away (undo of Ctrl+G, a delete): the same picture, in the graph that is left
    const kept = validPrefix(doc, this.viewPath);
    if (!samePath(kept, this.viewPath)) this.cam = this.scene.convert(this.cam, kept);
    this.scene.setDoc(doc);
    // drop selected ids that no longer exist (undo of an add, delete, a group gone)
    const path = validPrefix(doc, this.selPath);
    const ids = new Set(this.graphAt(path).nodes.map((n) => n.id));
    if (!samePath(path, this.selPath) || [...this.sel].some((id) => !ids.has(id)))
      this.setSelection(
        [...this.sel].filter((id) => ids.has(id) && samePath(path, this.selPath)),
        undefined,
        path,
      );
    if (this.toolHit && !this.tools.active && !samePath(validPrefix(doc, this.toolHit.path), this.toolHit.path))
      this.toolHit = null;
    if (!samePath(validPrefix(doc, this.viewPath), this.viewPath)) this.setCamera(this.cam);
    this.code.sync();
    this.breadcrumb.show(doc, this.viewPath);
    this.redraw();
  }

  // ---- drawing -------------------------------------------------------------------------

  private draw(ctx: CanvasRenderingContext2D, dpr: number): void {
    const doc = this.store.doc;
    if (this.scene.doc !== doc) this.scene.setDoc(doc);
    const tool = this.tools.active;
    const toolPath = this.toolPath;
    const empty = new Set<string>();
    const frame = this.panLayer.frame(
      ctx,
      this.cam,
      dpr,
      this.contentVersion,
      (c2d, camera, damage) =>
        drawScene(c2d, {
          camera,
          dpr,
          damage,
          scene: this.scene,
          graph: (path) => {
            const g = graphAtPath(doc, path);
            if (!g) return null;
            const here = samePath(path, this.selPath);
            const tooled = samePath(path, toolPath);
            return {
              edges: g.edges,
              order: this.drawOrder(path),
              selection: here ? this.sel : empty,
              active: here ? this.activeId : null,
              overlay: tooled ? this.tools.overlay() : null,
              hiddenEdge: tooled && tool instanceof WireTool ? tool.detachedEdge : null,
              hot: tooled ? this.hot : null,
            };
          },
          preview: (path, id) => this.previews?.get(previewKey(path, id)) ?? null,
          errors: (path, id) => this.errorsOf(id, path),
          codeMounted: (path, id) => this.code.isMounted(nodeKey(path, id)),
        }),
      this.exactFrame,
    );
    this.exactFrame = false;
    this.shownNodes = frame.shown;
    this.shown = this.shownNodes.filter((n) => n.path.length === 0).map((n) => n.id);
    // while a pan copies frames, nodes coming into view keep the pictures they have: their
    // previews render once the camera rests (the exact frame), so the pan is not held up by shaders
    if (!frame.cached) this.requestPreviews(dpr);
    const mounted = this.code.mountedCount;
    this.code.update(
      this.cam,
      this.shownNodes.map((n) => ({
        key: nodeKey(n.path, n.id),
        path: n.path,
        layout: n.layout,
        transform: n.transform,
      })),
      (path, node) => this.diagnostics.errorsOf(path, node),
    );
    // code editors that came mid-pan change their nodes' pictures: the pan layer draws those
    // tiles again; a moved picture is offset by whole device pixels: draw it exactly once the pan rests
    const editorsCame = this.code.mountedCount !== mounted;
    if (editorsCame && !(frame.cached && this.panLayer.invalidate((s) => this.code.isMounted(nodeKey(s.path, s.id)))))
      this.redraw();
    else if (frame.cached) this.armPanRest();
  }

  /** The exact picture once the camera has stopped for panRestMs (a copied frame is offset by whole device pixels). */
  private armPanRest(): void {
    if (this.panRest) clearTimeout(this.panRest);
    this.panRest = setTimeout(() => {
      this.panRest = null;
      this.drawExact();
    }, this.panRestMs);
  }

  /** The exact picture in the graph canvas at the next frame, keeping the pan layer for a pan that goes on. */
  private drawExact(): void {
    this.exactFrame = true;
    this.canvas.requestFrame();
  }

  /** Selected nodes draw on top, so a dragged node is never hidden under others. */
  private drawOrder(path: ScopePath = ROOT_PATH): string[] {
    const ids = this.graphAt(path).nodes.map((n) => n.id);
    if (this.sel.size === 0 || !samePath(path, this.selPath)) return ids;
    return [...ids.filter((id) => !this.sel.has(id)), ...ids.filter((id) => this.sel.has(id))];
  }

  private requestPreviews(dpr: number): void {
    if (!this.previews) return;
    const reqs: PreviewRequest[] = [];
    for (const { path, id, layout: l, transform: t } of this.shownNodes) {
      if (!l.preview) continue;
      // a node inside a group shows its preview once its card is big enough to show a picture
      if (path.length > 0 && l.rect.w * t.zoom < 40) continue;
      const size = Math.round(shownPreviewRect(l, detailAlpha(t.zoom))!.w * t.zoom * dpr);
      const mode = l.node.preview === 'sphere' || l.node.preview === 'plot' ? l.node.preview : 'slice';
      reqs.push({ key: previewKey(path, id), path, node: id, size, mode });
    }
    this.previews.setVisible(reqs);
  }

  /** A canvas pointer in the units of the graph under it (`retarget`: pick that graph again) or of the active tool's graph. */
  private localPointer(p: ToolPointer, retarget: boolean): ToolPointer {
    const graphs = {
      order: (path: ScopePath) => this.drawOrder(path),
      edges: (path: ScopePath) => this.graphAt(path).edges,
    };
    if (retarget || !this.toolHit) this.toolHit = hitScene(this.scene, this.cam, p.screen, graphs);
    const t = this.scene.screenTransform(this.cam, this.toolHit.path);
    return { ...p, world: { x: (p.screen.x - t.x) / t.zoom, y: (p.screen.y - t.y) / t.zoom } };
  }

  /** Screen rectangle of a world rectangle of the graph at `path`. */
  screenRectOf(
    rect: { x: number; y: number; w: number; h: number },
    path: ScopePath,
  ): { x: number; y: number; w: number; h: number } {
    const t = this.scene.screenTransform(this.cam, path);
    return { x: rect.x * t.zoom + t.x, y: rect.y * t.zoom + t.y, w: rect.w * t.zoom, h: rect.h * t.zoom };
  }

  // ---- tools ---------------------------------------------------------------------------

  private toolContext(): ToolContext {
    const ui: EditorUi = {
      openPalette: (screen, world, from) => this.openPalette(screen, world, from),
      editWidget: (node, widget, screen, component) => this.editWidget(node, widget, screen, component),
      hover: (hit, screen) => this.onHover(hit, screen),
    };
    // tools work in the graph under the pointer when they start (its units, selection, operations)
    return {
      camera: () => this.scene.convert(this.cam, this.toolPath),
      setCamera: (c) => this.setCamera(c),
      layouts: () => this.scene.layouts(this.toolPath),
      hit: (world) => this.hitAt(world, this.toolPath),
      selection: () => (samePath(this.selPath, this.toolPath) ? this.sel : new Set<string>()),
      setSelection: (ids, active) => this.setSelection(ids, active, this.toolPath),
      actions: this.frozenDuringGestures(
        editorActions(
          this.store,
          () => this.scopeOf(this.toolPath),
          () => this.graphAt(this.toolPath).edges,
        ),
      ),
      ui,
      edgesInto: (node, port) =>
        this.graphAt(this.toolPath).edges.filter((e) => e.to.node === node && e.to.port === port),
      connectProblem: (from, to) => this.connectProblem(from, to, this.toolPath),
      redraw: () => this.redraw(),
    };
  }

  /** Tools' actions whose gestures hold the group frames still (Scene.freeze). */
  private frozenDuringGestures(actions: EditorActions): EditorActions {
    return {
      ...actions,
      beginGesture: () => {
        this.scene.freeze(true);
        actions.beginGesture();
      },
      endGesture: () => {
        actions.endGesture();
        if (!this.store.inGesture) this.thaw();
      },
      cancelGesture: () => {
        actions.cancelGesture();
        this.thaw();
      },
    };
  }

  private thaw(): void {
    this.scene.freeze(false);
    this.setCamera(this.cam);
  }

  private hitAt(world: Point, path: ScopePath = ROOT_PATH): Hit {
    return hitTest(
      this.scene.layouts(path),
      this.drawOrder(path),
      this.graphAt(path).edges,
      world,
      this.scene.screenTransform(this.cam, path).zoom,
    );
  }

  /** Why a wire from `from` to `to` (in the graph at `path`) is not allowed, or null. */
  connectProblem(from: PortRef, to: PortRef, path: ScopePath = ROOT_PATH): string | null {
    return connectProblem(this.scene.layouts(path), this.graphAt(path).edges, from, to);
  }

  private onHover(hit: Hit, screen: Point): void {
    const hot = hit.kind === 'widget' ? { node: hit.node, widget: hit.widget.param } : null;
    if (hot?.node !== this.hot?.node || hot?.widget !== this.hot?.widget) {
      this.hot = hot;
      this.redraw();
    }
    // far away the preview fills the card (shownPreviewRect), beyond the layout's preview rectangle
    const path = this.toolPath;
    const l =
      'node' in hit && hit.kind !== 'socket' && hit.kind !== 'widget'
        ? this.scene.layouts(path).get(hit.node)
        : undefined;
    const t = this.scene.screenTransform(this.cam, path);
    const r = l ? shownPreviewRect(l, detailAlpha(t.zoom)) : null;
    const world = { x: (screen.x - t.x) / t.zoom, y: (screen.y - t.y) / t.zoom };
    if (l && r && this.previews && contains(r, world)) {
      const value = this.previews.valueAt(previewKey(path, l.node.id), (world.x - r.x) / r.w, (world.y - r.y) / r.h);
      this.readout.show(screen, value, portMeaning(this.graphAt(path), l.node.id));
    } else this.readout.hide();
  }

  // ---- commands ------------------------------------------------------------------------

  /** Opens the palette at a screen point (the pointer, or the view's centre); the node goes into the graph under that point. */
  openPalette(screen?: Point, world?: Point, from?: { ref: PortRef; type: string }): void {
    const s = screen ?? this.canvas.pointer;
    // a tool asking (a dropped wire) works in its graph; otherwise the graph under the point
    const path = world && from ? this.toolPath : this.pathAt(s);
    const w = world ?? screenToWorld(this.scene.convert(this.cam, path), s);
    const r = this.canvas.element.getBoundingClientRect();
    this.palette.show({
      clientX: r.left + s.x,
      clientY: r.top + s.y,
      ...(from ? { fromType: from.type } : {}),
      choose: (entry, input) => this.addNode(entry, w, from && input ? { from: from.ref, input } : undefined, path),
      closed: () => this.canvas.element.focus({ preventScroll: true }),
    });
  }

  /** The graph under a screen point (where a new or pasted node goes). */
  pathAt(screen: Point): ScopePath {
    return hitScene(this.scene, this.cam, screen, {
      order: (p) => this.drawOrder(p),
      edges: (p) => this.graphAt(p).edges,
    }).path;
  }

  /** Adds a node from a palette entry at a world point of the graph at `path`, connecting a wire to it when asked; one undo step. */
  addNode(
    entry: PaletteEntry,
    at: Point,
    connect?: { from: PortRef; input: string },
    path: ScopePath = ROOT_PATH,
  ): string | null {
    const g = this.graphAt(path);
    const scope = this.scopeOf(path);
    const base = entry.type === CODE_TYPE ? 'code' : entry.type.slice(entry.type.lastIndexOf('/') + 1);
    const id = newId(
      g.nodes.map((n) => n.id),
      base,
    );
    const position: [number, number] = [Math.round(at.x - (connect ? 0 : NODE_WIDTH / 2)), Math.round(at.y - 12)];
    const ops: Operation[] = [];
    let node: NodeInstance = {
      id,
      type: entry.type,
      position,
      params: {},
      ...(entry.code !== undefined ? { code: entry.code } : {}),
    };
    if (entry.saved) {
      const inserted = this.groups.insertSaved(entry.saved, scope);
      if (typeof inserted === 'string') {
        this.status(inserted, 'error');
        return null;
      }
      ops.push(...inserted.ops);
      node = {
        id: newId(
          g.nodes.map((n) => n.id),
          'group',
        ),
        type: 'group',
        group: inserted.group,
        position,
        params: {},
      };
    }
    ops.push({ kind: 'addNode', scope, node });
    if (connect)
      ops.push({
        kind: 'connect',
        scope,
        edge: {
          id: newId(
            g.edges.map((e) => e.id),
            'e',
          ),
          from: connect.from,
          to: { node: node.id, port: connect.input },
        },
      });
    if (!this.store.dispatch({ ops, label: `Add ${entry.title}` })) {
      this.status(this.store.lastError ?? 'could not add the node', 'error');
      return null;
    }
    this.setSelection([node.id], node.id, path);
    return node.id;
  }

  /** Deletes the selected nodes (and their wires). */
  deleteSelection(): void {
    const ids = [...this.sel];
    if (ids.length === 0) return;
    const scope = this.scopeOf(this.selPath);
    this.store.dispatch({ ops: ids.map((node) => ({ kind: 'removeNode' as const, scope, node })), label: 'Delete' });
    this.setSelection([], undefined, this.selPath);
  }

  /** Duplicates the selected nodes with the wires among them, offset a little. */
  duplicateSelection(): void {
    this.clipboard.duplicate();
  }

  /** Copies the selection as JSON to the system clipboard (and a fallback for pages without clipboard access). */
  copySelection(): Promise<void> {
    return this.clipboard.copy();
  }

  /** Pastes nodes from the clipboard at the pointer. */
  paste(text?: string): Promise<void> {
    return this.clipboard.paste(text, this.options.beforePaste);
  }

  undo(): void {
    this.code.flush();
    if (!this.store.undo()) this.status('Nothing to undo', 'info');
  }

  redo(): void {
    if (!this.store.redo()) this.status('Nothing to redo', 'info');
  }

  /** Sets a node's label (empty: back to the type's title); the node is in the selection's graph unless `path` says otherwise. */
  relabel(node: string, label: string, path: ScopePath = this.selPath): void {
    this.store.dispatch({
      ops: [{ kind: 'relabel', scope: this.scopeOf(path), node, ...(label.trim() ? { label: label.trim() } : {}) }],
      label: 'Rename',
    });
  }

  /** Sets a node's colour (undefined: back to its category colour). */
  recolour(node: string, color: string | undefined, path: ScopePath = this.selPath): void {
    this.store.dispatch({
      ops: [{ kind: 'recolour', scope: this.scopeOf(path), node, ...(color ? { color } : {}) }],
      label: 'Colour',
    });
  }

  /** Sets a parameter as one undo step. */
  setParam(node: string, name: string, value: ParamValue, path: ScopePath = this.selPath): void {
    this.store.dispatch({
      ops: [{ kind: 'setParam', scope: this.scopeOf(path), node, name, value }],
      label: 'Change parameter',
    });
  }

  /** Sets a node's preview mode. */
  setPreviewMode(node: string, preview: NodeInstance['preview'], path: ScopePath = this.selPath): void {
    this.store.dispatch({
      ops: [
        { kind: 'setPreview', scope: this.scopeOf(path), node, ...(preview && preview !== 'slice' ? { preview } : {}) },
      ],
      label: 'Preview mode',
    });
  }

  /** Turns a library node into a code node computing the same thing (codeConversion.ts), keeping id, wires and values. */
  convertToCode(id: string, path: ScopePath = ROOT_PATH): void {
    const node = this.graphAt(path).nodes.find((n) => n.id === id);
    if (!node) return;
    const replaced = toCodeNode(node);
    if (typeof replaced === 'string') return this.status(replaced, 'error');
    if (
      this.store.dispatch({
        ops: [{ kind: 'replaceNode', scope: this.scopeOf(path), node: replaced }],
        label: 'Edit as code',
      })
    )
      this.status(`${replaced.label} is now a code node: edit its GLSL in place`, 'info');
    else this.status(this.store.lastError ?? 'could not convert the node', 'error');
  }

  /** The context menu of the node under a page point (preview mode, edit as code, rename, frame); false over empty canvas. */
  openNodeMenu(clientX: number, clientY: number): boolean {
    return openNodeMenu(this, this.menu, clientX, clientY);
  }

  /** Inline rename over the node's header (a group node: its group's name). */
  renameNode(id: string, path: ScopePath = this.selPath): void {
    const l = this.scene.layouts(path).get(id);
    if (!l) return;
    const r = this.screenRectOf(l.header, path);
    this.popupPath = path;
    if (this.groups.renameFromHeader(l.node, path, r)) return;
    this.popups.textEntry({ x: r.x, y: r.y, w: Math.max(140, r.w), h: Math.max(22, r.h) }, l.title, (text) =>
      this.relabel(id, text === nodeTitleOfType(this.store.doc, l.node) ? '' : text, path),
    );
  }

  /** Zooms into a group node of the graph at `path` (double-click); false for other nodes. */
  private openGroup(id: string, path: ScopePath): boolean {
    const node = this.graphAt(path).nodes.find((n) => n.id === id);
    if (node?.type !== 'group' || !this.scene.childFrame(path, id)) return false;
    this.groups.enter([...path, id]);
    return true;
  }

  /** A one-line text entry over a screen rectangle (renames). */
  textEntry(rect: { x: number; y: number; w: number; h: number }, value: string, commit: (text: string) => void): void {
    this.popups.textEntry(rect, value, commit);
  }

  private editWidget(node: string, widget: WidgetLayout, screen: Point, component = 0): void {
    const path = this.toolPath;
    const r = this.screenRectOf(widget.rect, path);
    this.popupPath = path;
    this.popups.open(node, widget, r, screen, component);
  }

  /** Frames every node of the graph the view is in (Home). */
  frameAll(animate = true): void {
    this.animateTo(this.scene.framing(this.viewPath, this.cam, 60, 1.2), animate);
  }

  /** Frames the selected nodes (numpad . / F). */
  frameSelection(animate = true): void {
    const laid = this.scene.layouts(this.selPath);
    const box = union([...this.sel].flatMap((id) => (laid.get(id) ? [laid.get(id)!.rect] : [])));
    if (box) this.animateTo(frameRect(this.scene.convert(this.cam, this.selPath), box, 80, 4), animate);
    else this.frameAll(animate);
  }

  /** Zooms to make a node's code box editable (what a user does by wheeling in on it). */
  zoomToCode(id: string, animate = true, path: ScopePath = ROOT_PATH): void {
    const l = this.scene.layouts(path).get(id);
    if (!l?.code) return;
    const here = this.scene.convert(this.cam, path);
    const zoom = Math.min(14, Math.max(10.5 / l.code.font, here.zoom));
    const r = l.code.rect;
    this.animateTo(
      { ...here, zoom, x: r.x + r.w / 2, y: r.y + Math.min(r.h / 2, this.cam.height / zoom / 2 - 10) },
      animate,
    );
  }

  /** Zooms by a factor around the view's centre (keyboard +/-). */
  zoomBy(factor: number): void {
    this.setCamera(zoomAt(this.cam, { x: this.cam.width / 2, y: this.cam.height / 2 }, factor));
  }

  /** Whether a framing animation is running (tests wait for it to settle). */
  get animating(): boolean {
    return this.animation !== null;
  }

  /** Moves the camera to `target` (in any graph's units), animated over `ms`: in the units of the graph both ends share, zoom geometric. */
  animateTo(target: Camera, animate: boolean, ms = 260): void {
    if (this.animation !== null) cancelAnimationFrame(this.animation);
    if (!animate) {
      this.setCamera(target);
      return;
    }
    const a = this.cam.path ?? ROOT_PATH,
      b = target.path ?? ROOT_PATH;
    let common = 0;
    while (common < a.length && common < b.length && a[common] === b[common]) common++;
    const shared = a.slice(0, common);
    const from = this.scene.convert(this.cam, shared);
    const to = this.scene.convert({ ...target, width: this.cam.width, height: this.cam.height }, shared);
    const t0 = performance.now();
    const step = () => {
      const t = Math.min(1, (performance.now() - t0) / ms);
      const e = t < 0.5 ? 4 * t * t * t : 1 - Math.pow(-2 * t + 2, 3) / 2;
      this.setCamera(lerpCamera(from, { ...to, width: this.cam.width, height: this.cam.height }, e));
      this.animation = t < 1 ? requestAnimationFrame(step) : null;
    };
    this.animation = requestAnimationFrame(step);
  }

  private status(message: string, kind: 'info' | 'error'): void {
    this.options.status?.(message, kind);
  }

  /** Entries the palette lists beyond the library (the app's saved groups, "My nodes"). */
  setSavedEntries(entries: () => readonly PaletteEntry[]): void {
    this.palette.setExtraEntries(entries);
  }

  /** A status-bar message (group commands report through it). */
  notify(message: string, kind: 'info' | 'error'): void {
    this.status(message, kind);
  }

  /** The world point at the view's centre. */
  get centre(): Point {
    return { x: this.cam.x, y: this.cam.y };
  }

  /** Nodes on screen in the last frame. */
  get visibleNodes(): readonly string[] {
    return this.shown;
  }

  /** Whether a node's rectangle (of the graph at `path`) is on screen. */
  isOnScreen(id: string, path: ScopePath = ROOT_PATH): boolean {
    const l = this.scene.layouts(path).get(id);
    return l !== undefined && intersects(l.rect, visibleWorld(this.scene.convert(this.cam, path)));
  }

  // ---- keyboard (Blender's node editor where it has the shortcut) ------------------------

  private listenKeys(): void {
    Editor.lastUsed ??= this;
    this.element.addEventListener('pointerdown', this.markUsed, true);
    window.addEventListener('keydown', this.onWindowKeyDown);
    window.addEventListener('keyup', this.onWindowKeyUp);
  }

  private onKeyUp(e: KeyboardEvent): void {
    if (e.code === 'Space' && this.tools.spaceHeld) {
      this.tools.spaceHeld = false;
      if (!this.spaceUsed && !isTyping(e.target)) this.openPalette();
      this.redraw();
    }
  }

  /** Removes the editor: its elements, window and document listeners, observers, timers and animations. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    window.removeEventListener('keydown', this.onWindowKeyDown);
    window.removeEventListener('keyup', this.onWindowKeyUp);
    this.element.removeEventListener('pointerdown', this.markUsed, true);
    if (Editor.lastUsed === this) Editor.lastUsed = null;
    this.unsubscribePreviews?.();
    if (this.animation !== null) cancelAnimationFrame(this.animation);
    if (this.viewTimer) clearTimeout(this.viewTimer);
    this.unsubscribeSession();
    this.unsubscribeDiagnostics();
    if (this.panRest) clearTimeout(this.panRest);
    this.panLayer.dispose();
    this.menu.close();
    this.popups.dispose();
    this.palette.dispose();
    this.code.dispose();
    this.canvas.dispose();
    this.element.remove();
  }

  private onKeyDown(e: KeyboardEvent): void {
    if (isTyping(e.target) || this.palette.open || this.popups.isOpen) return;
    if (e.target instanceof Node && !this.element.contains(e.target) && e.target !== document.body) return;
    if (e.target === document.body && Editor.lastUsed !== null && Editor.lastUsed !== this) return;
    if (e.code === 'Space') {
      if (!this.tools.spaceHeld) {
        this.tools.spaceHeld = true;
        this.spaceUsed = false;
      }
      e.preventDefault();
      return;
    }
    const command = commandForKey(EDITOR_COMMANDS, 'editor', e);
    if (!command) return;
    command.run(this);
    e.preventDefault();
  }

  /** Selects every node of the graph in view (the A key, Edit > Select all). */
  selectAll(): void {
    this.setSelection(
      this.graphAt(this.viewPath).nodes.map((n) => n.id),
      undefined,
      this.viewPath,
    );
  }

  /** Escape: cancels the gesture of the active tool, else clears the selection. */
  cancel(): void {
    if (this.tools.active) this.tools.cancel();
    else this.setSelection([]);
  }

  /** Called by the app when a tool uses space-drag, so releasing space does not open the palette. */
  notePan(): void {
    if (this.tools.spaceHeld) this.spaceUsed = true;
  }

  /** The node of the root graph under a screen point (context menus, tests); see hitAtScreen for any depth. */
  nodeAt(screen: Point): string | null {
    const hit = this.hitAt(screenToWorld(this.scene.convert(this.cam, ROOT_PATH), screen));
    return 'node' in hit ? hit.node : null;
  }

  /** What is under a screen point at any depth: the graph's path, the hit and the point in its units. */
  hitAtScreen(screen: Point): SceneHit {
    return hitScene(this.scene, this.cam, screen, {
      order: (p) => this.drawOrder(p),
      edges: (p) => this.graphAt(p).edges,
    });
  }

  /** A tool pointer for a screen point (tests drive the tools without a mouse). */
  pointerAt(screen: Point, extra: Partial<ToolPointer> = {}): ToolPointer {
    return {
      screen,
      world: screenToWorld(this.cam, screen),
      button: 0,
      shift: false,
      ctrl: false,
      alt: false,
      time: performance.now(),
      ...extra,
    };
  }

  /** Whether a world point is inside a node's code box. */
  inCode(id: string, world: Point): boolean {
    const c = this.layouts.get(id)?.code;
    return c !== undefined && c !== null && contains(c.rect, world);
  }
}

function nodeTitleOfType(doc: GraphDocument, node: NodeInstance): string {
  return nodeTitle(doc, { ...node, label: undefined });
}

function isTyping(target: EventTarget | null): boolean {
  if (!(target instanceof HTMLElement)) return false;
  return (
    target.isContentEditable ||
    target.tagName === 'INPUT' ||
    target.tagName === 'TEXTAREA' ||
    target.tagName === 'SELECT'
  );
}
