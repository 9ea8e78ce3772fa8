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
 *
 * On a CPU raster (render/canvasRaster.ts) the scene is drawn in a canvas outside the page
 * and uploaded into the shown canvas, which keeps the browser's default (accelerated)
 * context: Chromium composites a CPU canvas as a tiled picture that it rasterizes again as
 * tiles come into view and at every change (on a software GPU, a quarter of each pan
 * frame), while an accelerated canvas is one texture that it only moves. A strip redraw
 * then moves the shown pixels on the GPU and uploads only the strips.
 */
import type { CanvasRaster } from '../../render/canvasRaster';
import { context2dSettings } from '../../render/canvasRaster';
import type { Camera } from '../camera';
import type { Rect } from '../geometry';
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

/**
 * Draws the scene through a camera (of any size) into a context; returns the nodes in view.
 * `damage` (CSS px of that camera): the context is clipped to these, so only what touches
 * them needs drawing.
 */
export type SceneDraw = (ctx: CanvasRenderingContext2D, camera: Camera, damage?: readonly Rect[]) => ShownNode[];

export class PanLayer {
  /** The canvas shown over the graph canvas. */
  private canvas: HTMLCanvasElement | null = null;
  /** Where the scene is drawn: the shown canvas's context, or (CPU raster) one outside the page, uploaded into `shownCtx`. */
  private ctx: CanvasRenderingContext2D | null = null;
  private shownCtx: CanvasRenderingContext2D | null = null;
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
    this.canvas = null;
    this.ctx = this.shownCtx = null;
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
      this.shownCtx = canvas.getContext('2d', { alpha: false });
      this.ctx = this.raster === 'cpu' ? document.createElement('canvas').getContext('2d', context2dSettings('cpu', false)) : this.shownCtx;
      this.under.after(canvas);
      this.canvas = canvas;
    }
    const ctx = this.ctx, shownCtx = this.shownCtx;
    if (!ctx || !shownCtx) return null;
    const old = this.cached;
    if (this.canvas.width !== w || this.canvas.height !== h) {
      this.canvas.width = ctx.canvas.width = w;
      this.canvas.height = ctx.canvas.height = h;
      this.canvas.style.width = `${cssW}px`;
      this.canvas.style.height = `${cssH}px`;
      this.cached = null;
    }
    // half the margin ahead of the camera in the direction it moves (whole CSS pixels): the next redraw comes later
    const ahead = (d: number) => (Math.sign(d) * Math.round(margin / 2)) / camera.zoom;
    let centre = { x: camera.x + ahead(motion.x), y: camera.y + ahead(motion.y) };
    const layerCamera = (x: number, y: number): Camera => ({ ...camera, x, y, width: cssW, height: cssH });
    const k = camera.zoom * dpr;
    /** Device-pixel rectangles [x, y, w, h] uncovered by moving the picture; null: draw it whole. */
    let strips: [number, number, number, number][] | null = null;
    if (old && this.cached === old && sameKey(old.key, key) && old.margin === margin) {
      // the same picture further on: move the pixels the layer shows and draw only the strips that uncovers
      const sx = Math.round((old.x - centre.x) * k), sy = Math.round((old.y - centre.y) * k);
      if (Math.abs(sx) < w / 2 && Math.abs(sy) < h / 2) {
        centre = { x: old.x - sx / k, y: old.y - sy / k };
        shownCtx.setTransform(1, 0, 0, 1, 0, 0);
        shownCtx.drawImage(this.canvas, sx, sy);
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
    const damage = strips?.map(([x0, y0, sw, sh]) => ({ x: x0 / dpr, y: y0 / dpr, w: sw / dpr, h: sh / dpr }));
    const shown = draw(ctx, layerCamera(centre.x, centre.y), damage);
    ctx.restore();
    if (ctx !== shownCtx) {
      // one upload of what was drawn: the strips, or the whole picture
      if (!strips) shownCtx.drawImage(ctx.canvas, 0, 0);
      else for (const [x0, y0, sw, sh] of strips) shownCtx.putImageData(ctx.getImageData(x0, y0, sw, sh), x0, y0);
    }
    this.draws++;
    this.cached = { key, ...centre, margin, shown };
    return this.cached;
  }
}
