/**
 * Panning moves a picture on the compositor; it does not redraw the graph. While only the
 * camera's centre moves, nothing in the picture changes but its offset, so the first frame
 * of a pan draws the scene once into a layer canvas larger than the view by a margin,
 * shows it over the graph canvas, and every following frame only sets the layer's CSS
 * transform: the browser's compositor moves a texture it already has, with no raster and
 * no upload (what map libraries do while a map is dragged). The layer is drawn again when
 * the pan leaves its margin or anything else changes (the content version, the zoom, the
 * size, the graph the view is in); when the pan rests, the editor draws the exact picture
 * into the graph canvas and the layer hides.
 */
import type { CanvasRaster } from '../../render/canvasRaster';
import { context2dSettings } from '../../render/canvasRaster';
import type { Camera } from '../camera';
import type { ShownNode } from './drawScene';

/** What makes two frames the same picture apart from the camera's centre. */
interface FrameKey {
  readonly version: number;
  readonly zoom: number;
  readonly path: string;
  readonly width: number;
  readonly height: number;
  readonly dpr: number;
}

function sameKey(a: FrameKey | null, b: FrameKey): boolean {
  return a !== null && a.version === b.version && a.zoom === b.zoom && a.path === b.path && a.width === b.width && a.height === b.height && a.dpr === b.dpr;
}

/** Draws the scene through a camera (of any size) into a context; returns what it drew. */
export type SceneDraw = (ctx: CanvasRenderingContext2D, camera: Camera) => ShownNode[];

export class PanLayer {
  private canvas: HTMLCanvasElement | null = null;
  private ctx: CanvasRenderingContext2D | null = null;
  /** The layer's picture: its key, camera centre, margin (CSS px) and the nodes it holds. */
  private cached: { key: FrameKey; x: number; y: number; margin: number; shown: ShownNode[] } | null = null;
  /** The last frame, on the layer or not: a frame with its key and another centre is a pan. */
  private last: { key: FrameKey; x: number; y: number } | null = null;
  /** Frames shown by moving the layer (the debug overlay and the benchmarks read it). */
  hits = 0;
  /** Times the layer was drawn. */
  draws = 0;
  /** Off: every frame is drawn into the graph canvas (benchmarks compare both). */
  enabled = true;

  /** `under`: the graph canvas, which the layer covers while it shows. */
  constructor(
    private readonly under: HTMLCanvasElement,
    private readonly raster: CanvasRaster,
  ) {}

  /** Whether the layer is on screen (a pan is going on). */
  get showing(): boolean {
    return this.canvas !== null && this.canvas.style.display !== 'none';
  }

  /**
   * Draws a frame: by moving the layer when this is a pan of the last frame, else into
   * `ctx` (`exact`: into `ctx`, keeping the layer's picture for the pan going on).
   * Returns the nodes on screen and whether the layer shows them, in which case the
   * caller draws the exact picture once the pan rests (the layer's offset is rounded to
   * whole device pixels).
   */
  frame(ctx: CanvasRenderingContext2D, camera: Camera, dpr: number, version: number, draw: SceneDraw, exact = false): { shown: ShownNode[]; cached: boolean } {
    const key: FrameKey = { version, zoom: camera.zoom, path: (camera.path ?? []).join('/'), width: camera.width, height: camera.height, dpr };
    const last = this.last;
    const panning = sameKey(last?.key ?? null, key) && (last!.x !== camera.x || last!.y !== camera.y);
    this.last = { key, x: camera.x, y: camera.y };
    if (exact || !panning || !this.enabled) {
      if (!exact || !this.enabled) this.cached = null;
      const shown = draw(ctx, camera);
      // the graph canvas holds the picture now; hiding the layer in the same task puts both changes in one compositor frame
      this.hide();
      return { shown, cached: false };
    }
    let c = this.cached;
    const reach = (p: { x: number; y: number; margin: number }) => Math.max(Math.abs(p.x - camera.x), Math.abs(p.y - camera.y)) * camera.zoom <= p.margin;
    if (!c || !sameKey(c.key, key) || !reach(c)) c = this.render(camera, dpr, key, draw, { x: camera.x - last!.x, y: camera.y - last!.y });
    if (!c) {
      this.hide();
      return { shown: draw(ctx, camera), cached: false };
    }
    // screen = layer + offset, in whole device pixels so the compositor does not resample it
    const ox = Math.round(((c.x - camera.x) * camera.zoom - c.margin) * dpr) / dpr;
    const oy = Math.round(((c.y - camera.y) * camera.zoom - c.margin) * dpr) / dpr;
    const style = this.canvas!.style;
    style.transform = `translate(${ox}px, ${oy}px)`;
    if (style.display !== 'block') {
      style.display = 'block';
      // the compositor would still draw the covered canvas every frame (on a software GPU, fill rate is what a frame costs)
      this.under.style.visibility = 'hidden';
    }
    this.hits++;
    return { shown: c.shown.map((s) => ({ ...s, transform: { zoom: s.transform.zoom, x: s.transform.x + ox, y: s.transform.y + oy } })), cached: true };
  }

  /** Forgets the layer's picture and hides it (its canvas is kept for the next pan). */
  clear(): void {
    this.cached = null;
    this.last = null;
    this.hide();
  }

  dispose(): void {
    this.clear();
    this.canvas?.remove();
    this.canvas = this.ctx = null;
  }

  private hide(): void {
    if (!this.canvas || this.canvas.style.display === 'none') return;
    this.canvas.style.display = 'none';
    this.under.style.visibility = '';
  }

  /** Draws the layer around the camera, reaching further the way the camera moves (`motion`, world units). */
  private render(camera: Camera, dpr: number, key: FrameKey, draw: SceneDraw, motion: { x: number; y: number }): PanLayer['cached'] {
    // a quarter of the view's mean side: a few redraws per sweep across the screen, on a
    // canvas about twice the view's area (its raster is what such a frame costs)
    const margin = Math.round((camera.width + camera.height) / 8);
    const w = Math.round((camera.width + 2 * margin) * dpr), h = Math.round((camera.height + 2 * margin) * dpr);
    if (!this.canvas) {
      const canvas = document.createElement('canvas');
      canvas.className = 'tg-pan-layer';
      canvas.setAttribute('aria-hidden', 'true');
      Object.assign(canvas.style, { position: 'absolute', left: '0', top: '0', pointerEvents: 'none', display: 'none', willChange: 'transform' });
      this.ctx = canvas.getContext('2d', context2dSettings(this.raster, false));
      this.under.after(canvas);
      this.canvas = canvas;
    }
    if (!this.ctx) return null;
    if (this.canvas.width !== w || this.canvas.height !== h) {
      this.canvas.width = w;
      this.canvas.height = h;
      this.canvas.style.width = `${w / dpr}px`;
      this.canvas.style.height = `${h / dpr}px`;
    }
    // half the margin ahead of the camera in the direction it moves: the next redraw comes later
    // (whole CSS pixels, so at rest the layer lines up with the exact picture)
    const ahead = (d: number) => (Math.sign(d) * Math.round(margin / 2)) / camera.zoom;
    const centre = { x: camera.x + ahead(motion.x), y: camera.y + ahead(motion.y) };
    this.ctx.setTransform(1, 0, 0, 1, 0, 0);
    const shown = draw(this.ctx, { ...camera, ...centre, width: camera.width + 2 * margin, height: camera.height + 2 * margin });
    this.draws++;
    this.cached = { key, ...centre, margin, shown };
    return this.cached;
  }
}
