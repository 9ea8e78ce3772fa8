/**
 * What each frame of the graph editor draws, and how it keeps up with a pan: a pan moves a
 * copied picture (draw/PanLayer.ts) and the exact picture comes once the camera rests;
 * previews that land mid-pan are drawn again in the tiles under their nodes. A frame drawn
 * exactly asks for the previews of the nodes it shows and places the code editors on them.
 */
import type { Diagnostic } from '../graph/diagnostic';
import { nodeKey } from '../graph/nodeKey';
import type { GraphDocument } from '../graph/types';
import { previewKey, type PreviewService } from '../render/preview/PreviewService';
import type { NodeDiagnostics } from '../session/NodeDiagnostics';
import type { Camera } from './camera';
import type { CodeOverlay } from './CodeOverlay';
import { drawScene, type ShownNode } from './draw/drawScene';
import type { PanLayer } from './draw/PanLayer';
import type { GraphCanvas } from './GraphCanvas';
import type { NodeSelection } from './NodeSelection';
import { previewRequests } from './previewRequests';
import type { Scene } from './scopes/Scene';
import { graphAtPath, samePath, type ScopePath } from './scopes/scopePath';
import type { ToolManager } from './tools/ToolManager';
import { WireTool } from './tools/WireTool';

/** How long after the last copied pan frame the picture is drawn again exactly (ms). */
export const PAN_REST_MS = 250;

/** What a frame reads of the editor as it is now. */
export interface PaintHost {
  readonly doc: GraphDocument;
  readonly scene: Scene;
  readonly camera: Camera;
  /** How long the camera must stand still before a pan rests (the exact picture is drawn). */
  readonly panRestMs: number;
  /** The graph the active tool works in: its overlay and hot widget show there. */
  readonly toolPath: ScopePath;
  drawOrder(path: ScopePath): string[];
  errorsOf(node: string, path: ScopePath): readonly Diagnostic[];
}

/** The editor's parts a frame draws from. */
export interface PaintParts {
  readonly canvas: GraphCanvas;
  readonly panLayer: PanLayer;
  readonly code: CodeOverlay;
  readonly previews: PreviewService | null;
  readonly diagnostics: NodeDiagnostics;
  readonly tools: ToolManager;
  readonly selection: NodeSelection;
  readonly hover: { readonly hot: { node: string; widget: string } | null };
}

export class GraphPainter {
  /** Bumps whenever what is drawn changes (not the camera alone): the pan layer copies a picture only of the same content. */
  private contentVersion = 0;
  private exactFrame = false;
  private panRest: ReturnType<typeof setTimeout> | null = null;
  private shownNodes: ShownNode[] = [];

  constructor(
    private readonly host: PaintHost,
    private readonly parts: PaintParts,
  ) {}

  /** Draws again because what is drawn changed (not just the camera). */
  redraw(): void {
    this.contentVersion++;
    this.parts.canvas.requestFrame();
  }

  /** A new camera alone is a new frame, not new content: a pan can copy the last picture. */
  cameraMoved(): void {
    this.parts.canvas.requestFrame();
    if (this.panRest) this.armPanRest();
  }

  /** Draws what the session's errors and previews change: underlines, red borders, landed pictures. Returns how to stop. */
  listen(): () => void {
    const { diagnostics, code, previews } = this.parts;
    const offErrors = diagnostics.onChange((source) => {
      code.setDiagnostics((path, node) => diagnostics.errorsOf(path, node));
      // the previews' errors come with pictures, which the previews' listener below draws
      if (source === 'compile') this.redraw();
    });
    const offPreviews = previews?.onChange((keys) => {
      diagnostics.previewsChanged();
      this.previewsLanded(keys);
    });
    return () => {
      offErrors();
      offPreviews?.();
    };
  }

  /**
   * Previews landed. Mid-pan, those are drawn again in the pan layer's tiles under their
   * nodes, not the whole layer; while the pan rests, the graph canvas is drawn exactly, keeping the layer.
   */
  private previewsLanded(keys: readonly string[]): void {
    const landed = new Set(keys);
    if (!this.parts.panLayer.invalidate((s) => landed.has(previewKey(s.path, s.id)))) this.redraw();
    else if (!this.parts.panLayer.showing) this.drawExact();
  }

  draw(ctx: CanvasRenderingContext2D, dpr: number): void {
    const { scene, doc, toolPath, camera } = this.host;
    const { panLayer, code, previews, tools, selection } = this.parts;
    if (scene.doc !== doc) scene.setDoc(doc);
    const tool = tools.active;
    const empty = new Set<string>();
    const frame = panLayer.frame(
      ctx,
      camera,
      dpr,
      this.contentVersion,
      (c2d, cam, damage) =>
        drawScene(c2d, {
          camera: cam,
          dpr,
          damage,
          scene,
          graph: (path) => {
            const g = graphAtPath(doc, path);
            if (!g) return null;
            const here = samePath(path, selection.path);
            const tooled = samePath(path, toolPath);
            return {
              edges: g.edges,
              order: this.host.drawOrder(path),
              selection: here ? selection.ids : empty,
              active: here ? selection.active : null,
              overlay: tooled ? tools.overlay() : null,
              hiddenEdge: tooled && tool instanceof WireTool ? tool.detachedEdge : null,
              hot: tooled ? this.parts.hover.hot : null,
            };
          },
          preview: (path, id) => previews?.get(previewKey(path, id)) ?? null,
          errors: (path, id) => this.host.errorsOf(id, path),
          codeMounted: (path, id) => code.isMounted(nodeKey(path, id)),
        }),
      this.exactFrame,
    );
    this.exactFrame = false;
    this.shownNodes = frame.shown;
    // while a pan copies frames, nodes coming into view keep the pictures they have: their
    // previews render once the camera rests (the exact frame), so the pan is not held up by shaders
    if (!frame.cached && previews) previews.setVisible(previewRequests(this.shownNodes, dpr));
    const mounted = code.mountedCount;
    code.update(
      camera,
      this.shownNodes.map((n) => ({
        key: nodeKey(n.path, n.id),
        path: n.path,
        layout: n.layout,
        transform: n.transform,
      })),
      (path, node) => this.parts.diagnostics.errorsOf(path, node),
    );
    // code editors that came mid-pan change their nodes' pictures: the pan layer draws those
    // tiles again; a moved picture is offset by whole device pixels: draw it exactly once the pan rests
    const editorsCame = code.mountedCount !== mounted;
    if (editorsCame && !(frame.cached && panLayer.invalidate((s) => code.isMounted(nodeKey(s.path, s.id)))))
      this.redraw();
    else if (frame.cached) this.armPanRest();
  }

  /** The exact picture once the camera has stopped for panRestMs (a copied frame is offset by whole device pixels). */
  private armPanRest(): void {
    if (this.panRest) clearTimeout(this.panRest);
    this.panRest = setTimeout(() => {
      this.panRest = null;
      this.drawExact();
    }, this.host.panRestMs);
  }

  /** The exact picture in the graph canvas at the next frame, keeping the pan layer for a pan that goes on. */
  private drawExact(): void {
    this.exactFrame = true;
    this.parts.canvas.requestFrame();
  }

  dispose(): void {
    if (this.panRest) clearTimeout(this.panRest);
  }
}
