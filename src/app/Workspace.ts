/**
 * The graph editor with its side panels (the main preview and the inspector), on one
 * DocumentSession: the markup, the parts and their wiring, shared by the web app (App.ts)
 * and the embedded editor (embed/TexgraphEditor.ts), so neither writes it again.
 */
import { Editor, type EditorOptions } from '../editor/Editor';
import { Inspector } from '../editor/Inspector';
import type { MainShape } from '../render/preview/MainPreview';
import { DocumentSession, type SessionOptions } from '../session/DocumentSession';
import type { GraphDocument } from '../graph/types';
import { attachMainPreviewInput } from '../editor/mainPreviewInput';
import { buildPreviewBar, showPreviewState } from './previewBar';

/** The graph section and the side panels; the host puts it where it wants it. */
export const WORKSPACE_HTML = `<main class="tg-main">
  <section class="tg-graph"></section>
  <aside class="tg-side">
    <div class="tg-panel tg-main-preview">
      <div class="tg-panel-head"><span>Preview</span><div class="tg-shapes"></div><button class="tg-btn tg-play" data-action="play" title="Play / pause time">▶</button></div>
      <div class="tg-main-canvas-wrap"><canvas class="tg-main-canvas"></canvas><div class="tg-main-error" hidden></div></div>
    </div>
    <div class="tg-panel tg-inspector-panel"><div class="tg-panel-head"><span>Inspector</span></div></div>
  </aside>
</main>`;

/** Options of a Workspace. */
export interface WorkspaceOptions extends Omit<SessionOptions, 'mainCanvas'>, EditorOptions {
  /** The main preview panel; default true. */
  readonly preview?: boolean;
  /** The inspector panel; default true. */
  readonly inspector?: boolean;
  /** The shape the main preview starts with; 'sphere' by default. */
  readonly shape?: MainShape;
}

export class Workspace {
  readonly session: DocumentSession;
  readonly editor: Editor;
  readonly inspector: Inspector | null;
  private readonly cleanups: (() => void)[] = [];

  /** `root` holds WORKSPACE_HTML. */
  constructor(root: HTMLElement, doc: GraphDocument, options: WorkspaceOptions = {}) {
    const preview = options.preview ?? true;
    const shape = options.shape ?? 'sphere';
    this.session = new DocumentSession(doc, {
      ...options,
      mainCanvas: preview ? root.querySelector<HTMLCanvasElement>('.tg-main-canvas') : null,
    });
    let inspector: Inspector | null = null;
    this.editor = new Editor(root.querySelector<HTMLElement>('.tg-graph')!, this.session, {
      ...options,
      onSelection: (ids, active, path) => {
        inspector?.show(active, path);
        options.onSelection?.(ids, active, path);
      },
    });
    this.inspector = inspector =
      (options.inspector ?? true)
        ? new Inspector(root.querySelector<HTMLElement>('.tg-inspector-panel')!, this.editor)
        : null;
    const main = this.session.main;
    main?.setShape(shape);
    if (main) {
      this.cleanups.push(main.onChange(() => showPreviewState(root, main)));
      this.cleanups.push(attachMainPreviewInput(root.querySelector<HTMLCanvasElement>('.tg-main-canvas')!, main));
    }
    if (preview) buildPreviewBar(root, main, shape, () => showPreviewState(root, main));
  }

  /** Removes the editor and frees the session (previews, device, WebGL context). */
  dispose(): void {
    for (const cleanup of this.cleanups.splice(0).reverse()) cleanup();
    this.editor.dispose();
    this.session.dispose();
  }
}
