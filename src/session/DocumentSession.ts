/**
 * One open document and everything derived from it: the store (the document, its undo
 * history, read-only mode), the GPU device, the node previews, the main preview and the
 * errors. A change flows one way: a transaction reaches the store, the session hands the
 * new document to the previews, the main preview and the diagnostics, then tells the views
 * (the graph editor, the inspector, the host page) what changed. The web app and the
 * embedded editor (createEditor) are both built on it.
 */
import type { GraphDocument } from '../graph/types';
import { canvasRasterFor, type CanvasRaster } from '../render/canvasRaster';
import { MainPreview } from '../render/preview/MainPreview';
import type { PreviewCompiler } from '../render/preview/PreviewCompiler';
import { PreviewService } from '../render/preview/PreviewService';
import { WebGL2Device } from '../render/webgl2/WebGL2Device';
import { EditorStore, type ChangeOrigin } from './EditorStore';
import { NodeDiagnostics } from './NodeDiagnostics';
import { structureChanged } from './structureChanged';

/** What a view is told after each change of the document. */
export interface SessionChange {
  readonly doc: GraphDocument;
  readonly prev: GraphDocument;
  readonly origin: ChangeOrigin;
  /** Nodes, wires, code, settings or groups changed (not only values or positions): the shaders change. */
  readonly structural: boolean;
}

/** Options of a DocumentSession. */
export interface SessionOptions {
  /** The canvas of the main preview; none: no main preview. */
  readonly mainCanvas?: HTMLCanvasElement | null;
  /** The compiler the previews use (the app's holds back code the user has not run). */
  readonly compiler?: PreviewCompiler;
  /** Every transaction is refused (createEditor's readOnly). */
  readonly readOnly?: boolean;
  /** The page the device's canvas belongs to (the host element's); this page by default. */
  readonly ownerDocument?: Document;
  /** Where the graph canvas rasterizes; chosen from the GPU when absent (render/canvasRaster.ts). */
  readonly raster?: CanvasRaster;
}

export class DocumentSession {
  readonly store: EditorStore;
  /** The WebGL2 device the previews share; null when the browser offers no WebGL2 (then `deviceError` says why). */
  readonly device: WebGL2Device | null;
  readonly deviceError: string | null;
  readonly raster: CanvasRaster;
  readonly previews: PreviewService | null;
  readonly main: MainPreview | null;
  /** The document's errors, on every node. */
  readonly diagnostics: NodeDiagnostics;
  private readonly listeners = new Set<(change: SessionChange) => void>();
  private readonly unsubscribe: () => void;
  private disposed = false;

  constructor(doc: GraphDocument, options: SessionOptions = {}) {
    this.store = new EditorStore(doc, { readOnly: options.readOnly ?? false });
    let device: WebGL2Device | null = null;
    let error: string | null = null;
    try {
      device = new WebGL2Device((options.ownerDocument ?? document).createElement('canvas'));
    } catch (e) {
      // No WebGL2: the graph still edits, without pictures.
      error = e instanceof Error ? e.message : String(e);
    }
    this.device = device;
    this.deviceError = error;
    this.raster = options.raster ?? canvasRasterFor(device?.info.renderer);
    this.previews = device
      ? new PreviewService(device, {
          cpuImages: this.raster === 'cpu',
          ...(options.compiler ? { compiler: options.compiler } : {}),
        })
      : null;
    this.main =
      device && options.mainCanvas
        ? new MainPreview(options.mainCanvas, device, options.compiler ? { compiler: options.compiler } : {})
        : null;
    this.diagnostics = new NodeDiagnostics(() => this.store.doc, this.previews);
    this.previews?.setDocument(doc);
    this.main?.setDocument(doc);
    this.unsubscribe = this.store.subscribe((next, prev, origin) => this.changed(next, prev, origin));
  }

  get doc(): GraphDocument {
    return this.store.doc;
  }

  get readOnly(): boolean {
    return this.store.readOnly;
  }

  /** Listens to every change of the document, after the previews and diagnostics have it; returns the function that stops listening. */
  onChange(listener: (change: SessionChange) => void): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  /** The compiler's answer changed for the same document (code the user held back now runs): every preview compiles again. */
  recompile(): void {
    this.previews?.recompile();
    this.main?.recompile();
    this.diagnostics.previewsChanged();
  }

  /** Resolves once the node previews and the main preview have no work left. */
  async whenIdle(): Promise<void> {
    await Promise.all([this.previews?.whenIdle(), this.main?.whenIdle()]);
  }

  /** Frees the previews, the device and its WebGL context. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.unsubscribe();
    this.listeners.clear();
    this.diagnostics.dispose();
    this.main?.dispose();
    this.previews?.dispose();
    this.device?.dispose();
    // Give the context back now rather than when the canvas is collected.
    this.device?.releaseContext();
  }

  private changed(doc: GraphDocument, prev: GraphDocument, origin: ChangeOrigin): void {
    const structural = structureChanged(prev, doc);
    this.previews?.setDocument(doc);
    this.main?.setDocument(doc);
    // previews waiting to compile again no longer count their errors
    this.diagnostics.previewsChanged();
    if (structural) this.diagnostics.schedule();
    const change: SessionChange = { doc, prev, origin, structural };
    for (const l of [...this.listeners]) l(change);
  }
}
