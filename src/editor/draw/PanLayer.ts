/**
 * Panning moves a picture on the compositor; it does not redraw the graph. While only the
 * camera's centre moves, nothing in the picture changes but its offset, so the first frame
 * of a pan draws the scene once into a layer canvas larger than the view by a margin,
 * shows it over the graph canvas, and every following frame only sets the layer's CSS
 * transform: the browser's compositor moves a texture it already has, with no raster and
 * no upload (what map libraries do while a map is dragged). When the pan leaves the
 * margin, the layer moves its own pixels and draws only the strips that uncovers; it is
 * drawn whole when anything else changes (the content version, the zoom, the size, the
 * graph the view is in). When the pan rests, the editor draws the exact picture into the
 * graph canvas and the layer hides.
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

/**
 * The layer's margin around the view (CSS px): a quarter of the view's mean side, so a
 * sweep across the screen redraws a few strips, on a canvas about twice the view's area.
 */
function marginOf(camera: Camera): number {
  return Math.round((camera.width + camera.height) / 8);
}

/** How far apart two camera centres are on screen (CSS px, the larger axis). */
function apart(a: { x: number; y: number }, camera: Camera): number {
  return Math.max(Math.abs(a.x - camera.x), Math.abs(a.y - camera.y)) * camera.zoom;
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
  /** Times the layer was drawn, and how many of those moved its pixels and drew only the uncovered strips. */
  draws = 0;
  shifted = 0;
  /** Off: every frame is drawn into the graph canvas (benchmarks compare both). */
  enabled = true;

  /** `under`: the graph canvas, which the layer covers while it shows. */
  constructor(
    private readonly under: HTMLCanvasElement,
    private readonly raster: CanvasRaster,
  ) {}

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
    // a move of more than the layer's margin in one frame is a jump (frame selection, a script), not a drag: drawn directly
    const step = last ? apart(last, camera) : 0;
    const panning = sameKey(last?.key ?? null, key) && step > 0 && step <= marginOf(camera);
    this.last = { key, x: camera.x, y: camera.y };
    if (exact || !panning || !this.enabled) {
      if (!exact || !this.enabled) this.cached = null;
      const shown = draw(ctx, camera);
      // the graph canvas holds the picture now; hiding the layer in the same task puts both changes in one compositor frame
      this.hide();
      return { shown, cached: false };
    }
    let c = this.cached;
    if (!c || !sameKey(c.key, key) || apart(c, camera) > c.margin) c = this.render(camera, dpr, key, draw, { x: camera.x - last!.x, y: camera.y - last!.y });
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
      // the compositor would still draw the covered canvas every frame (on a software GPU,
      // fill rate is what a frame costs); transparent, not hidden, so it keeps its pointer events
      this.under.style.opacity = '0';
    }
    this.hits++;
    return { shown: c.shown.map((s) => ({ ...s, transform: { zoom: s.transform.zoom, x: s.transform.x + ox, y: s.transform.y + oy } })), cached: true };
  }

  dispose(): void {
    this.cached = this.last = null;
    this.hide();
    this.canvas?.remove();
    this.canvas = this.ctx = null;
  }

  private hide(): void {
    if (!this.canvas || this.canvas.style.display === 'none') return;
    this.canvas.style.display = 'none';
    this.under.style.opacity = '';
  }

  /** Draws the layer around the camera, reaching further the way the camera moves (`motion`, world units). */
  private render(camera: Camera, dpr: number, key: FrameKey, draw: SceneDraw, motion: { x: number; y: number }): PanLayer['cached'] {
    const margin = marginOf(camera);
    const cssW = camera.width + 2 * margin, cssH = camera.height + 2 * margin;
    const w = Math.round(cssW * dpr), h = Math.round(cssH * dpr);
    if (!this.canvas) {
      const canvas = document.createElement('canvas');
      canvas.className = 'tg-pan-layer';
      canvas.setAttribute('aria-hidden', 'true');
      Object.assign(canvas.style, { position: 'absolute', left: '0', top: '0', pointerEvents: 'none', display: 'none', willChange: 'transform' });
      this.ctx = canvas.getContext('2d', context2dSettings(this.raster, false));
      this.under.after(canvas);
      this.canvas = canvas;
    }
    const ctx = this.ctx;
    if (!ctx) return null;
    const old = this.cached;
    if (this.canvas.width !== w || this.canvas.height !== h) {
      this.canvas.width = w;
      this.canvas.height = h;
      this.canvas.style.width = `${cssW}px`;
      this.canvas.style.height = `${cssH}px`;
      this.cached = null;
    }
    // half the margin ahead of the camera in the direction it moves (whole CSS pixels): the next redraw comes later
    const ahead = (d: number) => (Math.sign(d) * Math.round(margin / 2)) / camera.zoom;
    let centre = { x: camera.x + ahead(motion.x), y: camera.y + ahead(motion.y) };
    const layerCamera = (x: number, y: number): Camera => ({ ...camera, x, y, width: cssW, height: cssH });
    const k = camera.zoom * dpr;
    let strips: [number, number, number, number][] | null = null;
    if (old && this.cached === old && sameKey(old.key, key) && old.margin === margin) {
      // the same picture further on: move the pixels the layer has and rasterize only the strips
      // that uncovers (the scene is issued whole, clipped to them: its script costs little, its raster a lot)
      const sx = Math.round((old.x - centre.x) * k), sy = Math.round((old.y - centre.y) * k);
      if (Math.abs(sx) < w / 2 && Math.abs(sy) < h / 2) {
        centre = { x: old.x - sx / k, y: old.y - sy / k };
        ctx.setTransform(1, 0, 0, 1, 0, 0);
        ctx.drawImage(this.canvas, sx, sy);
        strips = [];
        if (sx !== 0) strips.push([sx > 0 ? 0 : w + sx, 0, Math.abs(sx), h]);
        if (sy !== 0) strips.push([Math.max(0, sx), sy > 0 ? 0 : h + sy, w - Math.abs(sx), Math.abs(sy)]);
      }
    }
    ctx.save();
    if (strips) {
      ctx.beginPath();
      for (const [x0, y0, sw, sh] of strips) ctx.rect(x0, y0, sw, sh);
      ctx.clip();
      this.shifted++;
    }
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    const shown = draw(ctx, layerCamera(centre.x, centre.y));
    ctx.restore();
    this.draws++;
    this.cached = { key, ...centre, margin, shown };
    return this.cached;
  }
}
