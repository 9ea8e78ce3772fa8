/**
 * A page that exercises the render side without the editor: a PreviewService drawing
 * per-node previews into a grid (the way the editor draws them, from the cached images)
 * and a MainPreview. Tests drive it through `window.harness`.
 */
import type { GraphDocument } from '../../src/graph/types';
import { MainPreview, type MainShape } from '../../src/render/preview/MainPreview';
import { attachMainPreviewInput } from '../../src/editor/mainPreviewInput';
import { PreviewService, type PreviewRequest } from '../../src/render/preview/PreviewService';
import { WebGL2Device } from '../../src/render/webgl2/WebGL2Device';
import { renderCase, type CaseImage, type CaseOptions } from './renderCase';
import { marbleDoc } from './docs';

interface Setup {
  /** The main preview shares the previews' device (draws through a 2D canvas) instead of owning one. */
  readonly shared?: boolean;
  readonly budgetMsPerFrame?: number;
  /** Leave out the main preview (to measure the node previews alone). */
  readonly main?: boolean;
}

let device: WebGL2Device | null = null;
let service: PreviewService | null = null;
let main: MainPreview | null = null;
let stopInput: (() => void) | null = null;
let visible: PreviewRequest[] = [];
let currentDoc: GraphDocument | null = null;
// The extension object must be kept: getExtension returns null while the context is lost.
const loseExtensions = new Map<string, WEBGL_lose_context>();
const grid = document.getElementById('grid') as HTMLCanvasElement;
let mainCanvas = document.getElementById('main') as HTMLCanvasElement;

function need<T>(value: T | null, what: string): T {
  if (value === null) throw new Error(`harness: call setup() before using the ${what}`);
  return value;
}

function drawGrid(): void {
  const ctx = grid.getContext('2d')!;
  ctx.fillStyle = '#222';
  ctx.fillRect(0, 0, grid.width, grid.height);
  const lines: string[] = [];
  visible.forEach((r, i) => {
    const x = 8 + (i % 4) * 98;
    const y = 8 + Math.floor(i / 4) * 110;
    const image = service?.get(r.key);
    // Drawn scaled from the cached image, as the editor does while zooming.
    if (image && image.version > 0) ctx.drawImage(image.source, x, y, 90, 90);
    ctx.fillStyle = image?.diagnostics.length ? '#f66' : '#aaa';
    ctx.fillText(`${r.node} ${r.mode} v${image?.version ?? 0}`, x, y + 102);
    if (image?.diagnostics.length) lines.push(`${r.node}: ${image.diagnostics.map((d) => d.message).join('; ')}`);
  });
  const s = service?.stats;
  document.getElementById('info')!.textContent =
    `${s ? `compiles ${s.shaderCompiles} links ${s.programLinks} draws ${s.draws} programs ${s.cachedPrograms}\n` : ''}${lines.join('\n')}`;
}

function imagePixels(key: string) {
  const image = need(service, 'preview service').get(key);
  if (!image) return null;
  let pixels: number[] = [];
  if (image.version > 0) {
    const canvas = new OffscreenCanvas(image.width, image.height);
    const ctx = canvas.getContext('2d')!;
    ctx.drawImage(image.source, 0, 0);
    pixels = Array.from(ctx.getImageData(0, 0, image.width, image.height).data);
  }
  return {
    width: image.width,
    height: image.height,
    version: image.version,
    stale: image.stale,
    diagnostics: image.diagnostics,
    pixels,
  };
}

const harness = {
  setup(options: Setup = {}): { renderer: string; floatTargets: boolean; parallelCompile: boolean } {
    harness.teardown();
    device = new WebGL2Device(new OffscreenCanvas(1, 1));
    service = new PreviewService(device, { budgetMsPerFrame: options.budgetMsPerFrame });
    service.onChange(() => drawGrid());
    // A canvas that never had a context: a shared-device main preview draws into it in 2D, an own one in WebGL2.
    const fresh = document.createElement('canvas');
    fresh.id = 'main';
    mainCanvas.replaceWith(fresh);
    mainCanvas = fresh;
    if (options.main === false)
      return {
        renderer: device.info.renderer,
        floatTargets: device.floatTargets,
        parallelCompile: device.parallelCompile,
      };
    main = new MainPreview(mainCanvas, options.shared ? device : new WebGL2Device(mainCanvas));
    stopInput = attachMainPreviewInput(mainCanvas, main);
    main.onChange(() => {
      document.getElementById('mainInfo')!.textContent =
        main!.lastError.map((d) => d.message).join('\n') ||
        `${main!.shape} t=${main!.time.toFixed(2)} frames ${main!.framesDrawn}`;
    });
    return {
      renderer: device.info.renderer,
      floatTargets: device.floatTargets,
      parallelCompile: device.parallelCompile,
    };
  },
  teardown(): void {
    stopInput?.();
    stopInput = null;
    main?.dispose();
    service?.dispose();
    device?.dispose();
    main = null;
    service = null;
    device = null;
    visible = [];
  },
  setDocument(doc: GraphDocument): void {
    currentDoc = doc;
    need(service, 'preview service').setDocument(doc);
    main?.setDocument(doc);
  },
  show(requests: PreviewRequest[]): void {
    visible = requests;
    need(service, 'preview service').setVisible(requests);
    drawGrid();
  },
  async idle(): Promise<void> {
    await Promise.all([need(service, 'preview service').whenIdle(), main?.whenIdle()]);
    drawGrid();
  },
  image: imagePixels,
  valueAt(key: string, u: number, v: number): number[] | null {
    return need(service, 'preview service').valueAt(key, u, v);
  },
  /**
   * A slider drag as the editor does it: one transaction (a new document) per pointer
   * event, one event per animation frame. Reports the synchronous cost of each
   * setDocument, the preview work per frame, and what the GPU was asked to build.
   */
  async dragParam(node: string, param: string, values: number[]) {
    const s = need(service, 'preview service');
    const before = need(device, 'device').stats;
    s.resetTiming();
    const setDocMs: number[] = [];
    const frameGaps: number[] = [];
    let last = performance.now();
    for (const value of values) {
      const doc = need(currentDoc, 'document');
      const next = {
        ...doc,
        nodes: doc.nodes.map((n) => (n.id === node ? { ...n, params: { ...n.params, [param]: value } } : n)),
      };
      const t0 = performance.now();
      harness.setDocument(next);
      setDocMs.push(performance.now() - t0);
      await new Promise((resolve) => requestAnimationFrame(resolve));
      const now = performance.now();
      frameGaps.push(now - last);
      last = now;
    }
    await harness.idle();
    const after = need(device, 'device').stats;
    return {
      setDocumentMaxMs: Math.max(...setDocMs),
      setDocumentMeanMs: setDocMs.reduce((a, b) => a + b, 0) / setDocMs.length,
      frameGapMeanMs: frameGaps.reduce((a, b) => a + b, 0) / frameGaps.length,
      timing: s.timing,
      links: after.programLinks - before.programLinks,
      compiles: after.shaderCompiles - before.shaderCompiles,
      draws: after.draws - before.draws,
      mainFrames: main?.framesDrawn ?? 0,
    };
  },
  /** Golden cases rendered as the Mesa batch renderer renders them (see renderCase.ts). */
  renderCases(
    cases: { name: string; doc: GraphDocument; options: CaseOptions }[],
  ): { name: string; image: CaseImage }[] {
    const own = new WebGL2Device(new OffscreenCanvas(1, 1));
    try {
      return cases.map((c) => {
        try {
          return { name: c.name, image: renderCase(own, c.doc, c.options) };
        } catch (e) {
          return { name: c.name, image: { ok: false, message: String(e instanceof Error ? e.message : e) } };
        }
      });
    } finally {
      own.dispose();
    }
  },
  /** The live objects, for poking at from a debugging session. */
  internals() {
    return { device, service, main };
  },
  /** Where the work stands (for debugging slow runs). */
  progress() {
    const s = need(service, 'preview service');
    return {
      busy: s.busy,
      stats: s.stats,
      images: visible.map((r) => ({
        node: r.node,
        version: s.get(r.key)?.version ?? 0,
        errors: s.get(r.key)?.diagnostics.length ?? 0,
      })),
      main: main ? { frames: main.framesDrawn, errors: main.lastError.length } : null,
    };
  },
  stats() {
    return {
      previews: need(service, 'preview service').stats,
      main: need(main, 'main preview').stats,
      device: need(device, 'device').stats,
    };
  },
  /** Loses the previews' context (WEBGL_lose_context) and resolves once the device has reported it. */
  loseContext(which: 'previews' | 'main'): Promise<void> {
    const gl =
      which === 'previews' ? need(device, 'device').gl : (mainCanvas.getContext('webgl2') as WebGL2RenderingContext);
    const ext = gl.getExtension('WEBGL_lose_context');
    if (!ext) throw new Error('WEBGL_lose_context is not available');
    loseExtensions.set(which, ext);
    return new Promise((resolve) => {
      gl.canvas.addEventListener('webglcontextlost', () => setTimeout(resolve, 0), { once: true });
      ext.loseContext();
    });
  },
  restoreContext(which: 'previews' | 'main'): Promise<void> {
    const gl =
      which === 'previews' ? need(device, 'device').gl : (mainCanvas.getContext('webgl2') as WebGL2RenderingContext);
    const ext = loseExtensions.get(which);
    return new Promise((resolve) => {
      gl.canvas.addEventListener('webglcontextrestored', () => setTimeout(resolve, 0), { once: true });
      ext!.restoreContext();
    });
  },
  setShape(shape: MainShape): void {
    need(main, 'main preview').setShape(shape);
  },
  setMainTime(t: number): void {
    need(main, 'main preview').setTime(t);
  },
  play(): void {
    need(main, 'main preview').play();
  },
  pause(): void {
    need(main, 'main preview').pause();
  },
  setDisplacementScale(s: number): void {
    need(main, 'main preview').setDisplacementScale(s);
  },
  mainState() {
    const m = need(main, 'main preview');
    return {
      errors: m.lastError,
      animated: m.animated,
      playing: m.isPlaying,
      time: m.time,
      frames: m.framesDrawn,
      camera: m.camera,
      shape: m.shape,
    };
  },
  mainPixels() {
    const { width, height, data } = need(main, 'main preview').readPixels();
    return { width, height, pixels: Array.from(data) };
  },
};

declare global {
  interface Window {
    harness: typeof harness;
    /** The render classes, for specs that drive them directly. */
    renderModules: { WebGL2Device: typeof WebGL2Device };
  }
}
window.harness = harness;
window.renderModules = { WebGL2Device };

// Opened by hand (?demo): the marble graph with every preview mode, shape buttons and play/pause.
if (new URLSearchParams(location.search).has('demo')) {
  harness.setup({ shared: true });
  const doc = marbleDoc();
  harness.setDocument(doc);
  harness.show(
    doc.nodes.map((n, i) => ({
      key: `|${n.id}`,
      path: [],
      node: n.id,
      size: 96,
      mode: i === 4 ? 'sphere' : i === 3 ? 'plot' : 'slice',
    })),
  );
  const bar = document.createElement('div');
  for (const shape of ['sphere', 'cube', 'cylinder', 'plane', '2d'] as const) {
    const button = document.createElement('button');
    button.textContent = shape;
    button.onclick = () => harness.setShape(shape);
    bar.append(button);
  }
  const play = document.createElement('button');
  play.textContent = 'play/pause';
  play.onclick = () => (main?.isPlaying ? harness.pause() : harness.play());
  bar.append(play);
  document.body.prepend(bar);
}
