/**
 * The canvas element: sizing for the device pixel ratio, pointer, wheel and touch input
 * turned into camera moves and tool events, and frames drawn on demand (one
 * requestAnimationFrame per burst of changes, nothing when idle).
 */
import { context2dSettings, type CanvasRaster } from '../render/canvasRaster';
import { panBy, screenToWorld, zoomAt, type Camera } from './camera';
import type { Point } from './geometry';
import type { ToolPointer } from './tools/Tool';
import { WheelClassifier } from './wheelGesture';

/** What the canvas reports to its owner. */
export interface GraphCanvasHost {
  camera(): Camera;
  setCamera(c: Camera): void;
  /** The camera after a zoom by `factor` around `at` (zoomAt unless the owner steers it); `pinch`: a trackpad pinch. */
  wheelZoom?(c: Camera, at: Point, factor: number, pinch: boolean): Camera;
  pointerDown(p: ToolPointer): void;
  pointerMove(p: ToolPointer): void;
  pointerUp(p: ToolPointer): void;
  pointerCancel(): void;
  pointerLeave(): void;
  /** Draws a frame (the context is reset to identity before the call). */
  draw(ctx: CanvasRenderingContext2D, dpr: number): void;
  cursor(): string;
}

export class GraphCanvas {
  readonly element: HTMLCanvasElement;
  private readonly ctx: CanvasRenderingContext2D;
  private dpr = 1;
  private frameRequested = false;
  private lastPointer: Point = { x: 0, y: 0 };
  private inside = false;
  private readonly touches = new Map<number, Point>();
  private pinch: { dist: number; mid: Point } | null = null;
  private readonly wheel = new WheelClassifier();
  private readonly resizeObserver: ResizeObserver;
  /** Frames drawn, and the time the last one took (the debug overlay shows them). */
  frames = 0;
  lastFrameMs = 0;

  constructor(
    private readonly container: HTMLElement,
    private readonly host: GraphCanvasHost,
    /** Where the canvas rasterizes (render/canvasRaster.ts). */
    readonly raster: CanvasRaster = 'gpu',
  ) {
    this.element = document.createElement('canvas');
    this.element.className = 'tg-graph-canvas';
    this.element.tabIndex = 0;
    container.appendChild(this.element);
    const ctx = this.element.getContext('2d', context2dSettings(raster, false));
    if (!ctx) throw new Error('Canvas 2D is not available in this browser');
    this.ctx = ctx;
    this.resizeObserver = new ResizeObserver(() => this.resize());
    this.resizeObserver.observe(container);
    this.resize();
    this.listen();
  }

  /** The pointer's last position on the canvas (CSS px). */
  get pointer(): Point {
    return this.lastPointer;
  }

  /** Whether the pointer is over the canvas now (not on a menu or a panel). */
  get pointerInside(): boolean {
    return this.inside;
  }

  private resize(): void {
    const r = this.container.getBoundingClientRect();
    this.dpr = Math.min(window.devicePixelRatio || 1, 2);
    this.element.width = Math.max(1, Math.round(r.width * this.dpr));
    this.element.height = Math.max(1, Math.round(r.height * this.dpr));
    this.element.style.width = `${r.width}px`;
    this.element.style.height = `${r.height}px`;
    this.host.setCamera({ ...this.host.camera(), width: r.width, height: r.height });
    this.requestFrame();
  }

  /** Schedules a redraw on the next animation frame (many calls, one frame). */
  requestFrame(): void {
    if (this.frameRequested) return;
    this.frameRequested = true;
    requestAnimationFrame(() => {
      this.frameRequested = false;
      const t0 = performance.now();
      this.host.draw(this.ctx, this.dpr);
      this.lastFrameMs = performance.now() - t0;
      this.frames++;
      this.element.style.cursor = this.host.cursor();
    });
  }

  /** Draws synchronously (tests and exports). */
  drawNow(): void {
    this.host.draw(this.ctx, this.dpr);
  }

  private toolPointer(e: PointerEvent | MouseEvent): ToolPointer {
    const r = this.element.getBoundingClientRect();
    const screen = { x: e.clientX - r.left, y: e.clientY - r.top };
    this.lastPointer = screen;
    this.inside = true;
    return {
      screen,
      world: screenToWorld(this.host.camera(), screen),
      button: e.button,
      shift: e.shiftKey,
      ctrl: e.ctrlKey || e.metaKey,
      alt: e.altKey,
      time: e.timeStamp,
    };
  }

  private listen(): void {
    const el = this.element;
    el.addEventListener('pointerdown', (e) => {
      el.focus({ preventScroll: true });
      if (e.pointerType === 'touch') {
        this.touches.set(e.pointerId, { x: e.clientX, y: e.clientY });
        if (this.touches.size === 2) {
          this.host.pointerCancel();
          this.pinch = this.pinchState();
          return;
        }
      }
      if (e.button === 2) return;
      el.setPointerCapture(e.pointerId);
      this.host.pointerDown(this.toolPointer(e));
      e.preventDefault();
    });
    el.addEventListener('pointermove', (e) => {
      if (e.pointerType === 'touch' && this.touches.has(e.pointerId)) {
        this.touches.set(e.pointerId, { x: e.clientX, y: e.clientY });
        if (this.pinch && this.touches.size === 2) {
          this.applyPinch();
          return;
        }
      }
      this.host.pointerMove(this.toolPointer(e));
    });
    const end = (e: PointerEvent) => {
      this.touches.delete(e.pointerId);
      if (this.pinch) {
        if (this.touches.size < 2) this.pinch = null;
        return;
      }
      if (el.hasPointerCapture(e.pointerId)) el.releasePointerCapture(e.pointerId);
      this.host.pointerUp(this.toolPointer(e));
    };
    el.addEventListener('pointerup', end);
    el.addEventListener('pointercancel', () => {
      this.touches.clear();
      this.pinch = null;
      this.host.pointerCancel();
    });
    el.addEventListener('pointerleave', () => {
      this.inside = false;
      this.host.pointerLeave();
    });
    el.addEventListener('contextmenu', (e) => e.preventDefault());
    el.addEventListener('wheel', (e) => this.onWheel(e), { passive: false });
  }

  /** Wheel zooms around the cursor; a trackpad's two-finger scroll pans, its pinch (ctrl+wheel) zooms (wheelGesture.ts). */
  private onWheel(e: WheelEvent): void {
    e.preventDefault();
    const r = this.element.getBoundingClientRect();
    const at = { x: e.clientX - r.left, y: e.clientY - r.top };
    const legacy = (e as WheelEvent & { wheelDeltaY?: number }).wheelDeltaY;
    const g = this.wheel.classify({
      deltaX: e.deltaX,
      deltaY: e.deltaY,
      deltaMode: e.deltaMode,
      ctrlKey: e.ctrlKey,
      shiftKey: e.shiftKey,
      timeStamp: e.timeStamp,
      ...(e.isTrusted && legacy !== undefined ? { wheelDeltaY: legacy } : {}),
    });
    const c = this.host.camera();
    this.host.setCamera(
      g.kind === 'pan'
        ? panBy(c, g.dx, g.dy)
        : (this.host.wheelZoom?.(c, at, g.factor, e.ctrlKey) ?? zoomAt(c, at, g.factor)),
    );
  }

  private pinchState(): { dist: number; mid: Point } {
    const [a, b] = [...this.touches.values()];
    const r = this.element.getBoundingClientRect();
    return { dist: Math.hypot(a.x - b.x, a.y - b.y), mid: { x: (a.x + b.x) / 2 - r.left, y: (a.y + b.y) / 2 - r.top } };
  }

  private applyPinch(): void {
    const now = this.pinchState();
    const before = this.pinch!;
    let c = panBy(this.host.camera(), now.mid.x - before.mid.x, now.mid.y - before.mid.y);
    c = zoomAt(c, now.mid, now.dist / Math.max(1, before.dist));
    this.host.setCamera(c);
    this.pinch = now;
  }

  dispose(): void {
    this.resizeObserver.disconnect();
    this.element.remove();
  }
}
