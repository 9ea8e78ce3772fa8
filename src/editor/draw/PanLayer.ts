/**
 * Panning moves pictures on the compositor; it does not redraw the graph. While only the
 * camera's centre moves, nothing in the picture changes but its offset, so a pan shows a
 * layer of tiles (canvases of 512 CSS px, what map libraries do while a map is dragged)
 * over the graph canvas, and every frame only sets the layer's CSS transform: the browser's
 * compositor moves textures it already has. The tiles under the view are drawn when they
 * are first needed; the ring of tiles around it is drawn a few tiles a frame, ahead of the
 * pan's direction, so that a steady pan rarely waits for one. A node whose picture changes
 * mid-pan (a preview that lands) has only the tiles under it drawn again; the layer starts
 * again when anything else changes (the content version, the zoom, the size, the graph the
 * view is in). When the pan rests, the editor draws the exact picture into the graph canvas and
 * the layer hides.
 *
 * Tiles keep the browser's default (accelerated) context. On a CPU raster
 * (render/canvasRaster.ts) the scene is drawn in a canvas outside the page and each tile's
 * pixels are uploaded into it: Chromium composites a CPU canvas as a tiled picture that it
 * rasterizes again as it comes into view and at every change, which on a software GPU cost
 * a quarter of each pan frame, while an accelerated canvas is one texture it only moves.
 */
import type { CanvasRaster } from '../../render/canvasRaster';
import { context2dSettings } from '../../render/canvasRaster';
import type { Camera } from '../camera';
import { inflate, intersects, type Rect } from '../geometry';
import { nodeReach, type ShownNode } from './drawScene';

/**
 * A tile's side in CSS px. Each tile is a composited layer, and every pan frame commits
 * them all: 512 px tiles panned 500 nodes faster than 256 px ones (about 51 against 45
 * frames/s on SwiftShader), at the cost of bigger draws ahead of the pan.
 */
const TILE_CSS = 512;
/** Tiles drawn ahead of the view in one frame at most, and the time they may take (ms). */
const AHEAD_PER_FRAME = 3;
const AHEAD_BUDGET_MS = 4;
/**
 * Tiles further than this (in tiles) from the view go back to the pool. One ring beyond the
 * ring drawn ahead: a pan that turns back finds its tiles (keeping only the ahead ring drew
 * twice the tiles in the benchmark's back-and-forth pans, and halved the frame rate at zoom 0.5).
 */
const KEEP_RING = 2;
/**
 * Tile pixels kept at most, in the layer and the pool (bytes of RGBA texture): the view and
 * the ring drawn ahead are kept whatever it says, then farther tiles go, the farthest first.
 * At 1x device pixels it holds the two rings of a full-screen view; at 2x, where a tile is
 * 4 MiB, the second ring goes first (without a cap a pan held about ten views' area of tiles).
 */
const MAX_TILE_BYTES = 64 * 2 ** 20;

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
  return (
    a !== null &&
    a.version === b.version &&
    a.zoom === b.zoom &&
    a.path === b.path &&
    a.width === b.width &&
    a.height === b.height &&
    a.dpr === b.dpr
  );
}

/** A camera move of more than this in one frame (CSS px) is a jump (frame selection, a script), not a drag. */
function jumpOf(camera: Camera): number {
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

interface Tile {
  readonly canvas: HTMLCanvasElement;
  readonly ctx: CanvasRenderingContext2D;
  i: number;
  j: number;
}

/** The picture a pan shows: tiles around the camera where the pan started. */
interface Layer {
  readonly key: FrameKey;
  /** A tile's side in device px. */
  readonly td: number;
  /** The camera centre where the layer's device pixel (0, 0) is the view's top-left corner. */
  readonly x: number;
  readonly y: number;
  readonly tiles: Map<string, Tile>;
  /** Every node the drawn tiles hold, with its transform to layer CSS px. */
  readonly nodes: Map<string, ShownNode>;
}

const tileKey = (i: number, j: number) => `${i},${j}`;

export class PanLayer {
  /** The element moved by the pan (class tg-pan-layer); it holds the tiles. */
  private element: HTMLDivElement | null = null;
  /** Where the scene is drawn before its pixels go to tiles (outside the page). */
  private scratch: CanvasRenderingContext2D | null = null;
  private tileScratch: CanvasRenderingContext2D | null = null;
  private layer: Layer | null = null;
  private readonly spare: Tile[] = [];
  /** The last frame, on the layer or not: a frame with its key and another centre is a pan. */
  private last: { key: FrameKey; x: number; y: number } | null = null;
  /** Frames shown by moving the layer (the debug overlay and the benchmarks read it). */
  hits = 0;
  /** Layers started (a pan, or a change of content mid-pan), times the scene was drawn for tiles, tiles drawn, and tiles drawn before the view reached them. */
  starts = 0;
  draws = 0;
  tilesDrawn = 0;
  ahead = 0;
  /** Off: every frame is drawn into the graph canvas (benchmarks compare both). */
  enabled = true;

  /** `under`: the graph canvas, which the layer covers while it shows. */
  constructor(
    private readonly under: HTMLCanvasElement,
    private readonly raster: CanvasRaster,
  ) {}

  /**
   * Draws a frame: by moving the layer when this is a pan of the last frame, else into
   * `ctx` (`exact`: into `ctx`, keeping the layer for the pan going on). Returns the nodes
   * on screen and whether the layer shows them, in which case the caller draws the exact
   * picture once the pan rests (the layer's offset is rounded to whole device pixels).
   */
  frame(
    ctx: CanvasRenderingContext2D,
    camera: Camera,
    dpr: number,
    version: number,
    draw: SceneDraw,
    exact = false,
  ): { shown: ShownNode[]; cached: boolean } {
    const key: FrameKey = {
      version,
      zoom: camera.zoom,
      path: (camera.path ?? []).join('/'),
      width: camera.width,
      height: camera.height,
      dpr,
    };
    const last = this.last;
    const step = last ? apart(last, camera) : 0;
    const panning = sameKey(last?.key ?? null, key) && step > 0 && step <= jumpOf(camera);
    this.last = { key, x: camera.x, y: camera.y };
    if (exact || !panning || !this.enabled || !this.ready()) {
      if (!exact || !this.enabled) this.drop();
      const shown = draw(ctx, camera);
      // the graph canvas holds the picture now; hiding the layer in the same task puts both changes in one compositor frame
      this.hide();
      return { shown, cached: false };
    }
    if (!this.layer || !sameKey(this.layer.key, key)) this.start(key, camera);
    const layer = this.layer!;
    const td = layer.td;
    const k = camera.zoom * dpr;
    // the view in layer device px, offset by whole device pixels so the compositor does not resample the tiles
    const vx = Math.round((camera.x - layer.x) * k),
      vy = Math.round((camera.y - layer.y) * k);
    const vw = Math.round(camera.width * dpr),
      vh = Math.round(camera.height * dpr);
    const span = {
      i0: Math.floor(vx / td),
      i1: Math.floor((vx + vw - 1) / td),
      j0: Math.floor(vy / td),
      j1: Math.floor((vy + vh - 1) / td),
    };
    const missing: [number, number][] = [];
    for (let j = span.j0; j <= span.j1; j++)
      for (let i = span.i0; i <= span.i1; i++) if (!layer.tiles.has(tileKey(i, j))) missing.push([i, j]);
    if (missing.length) this.drawTiles(layer, missing, camera, dpr, draw);
    this.drawAhead(layer, span, { x: camera.x - last!.x, y: camera.y - last!.y }, camera, dpr, draw);
    this.recycle(layer, span);
    const style = this.element!.style;
    style.transform = `translate(${-vx / dpr}px, ${-vy / dpr}px)`;
    if (style.display !== 'block') {
      style.display = 'block';
      // the compositor would still draw the covered canvas every frame (on a software GPU,
      // fill rate is what a frame costs); transparent, not hidden, so it keeps its pointer events
      this.under.style.opacity = '0';
    }
    this.hits++;
    return { shown: this.shownIn(layer, vx / dpr, vy / dpr, camera), cached: true };
  }

  /** Whether a pan shows the layer now. */
  get showing(): boolean {
    return this.layer !== null && this.element?.style.display === 'block';
  }

  /**
   * Mid-pan (the layer showing, or kept while the pan rests), nodes whose picture changed
   * (a preview that landed) are drawn again in the tiles under them at the next pan frame,
   * instead of the whole layer starting again. False when there is no layer: the caller
   * redraws as usual.
   */
  invalidate(changed: (node: ShownNode) => boolean): boolean {
    const layer = this.layer;
    if (!layer) return false;
    const cell = layer.td / layer.key.dpr;
    for (const s of layer.nodes.values()) {
      if (!changed(s)) continue;
      // the node and what it draws beyond its rectangle, as drawScene culls it
      const r = inflate(screenRect(s, 0, 0), nodeReach(s.transform.zoom) * s.transform.zoom);
      for (let j = Math.floor(r.y / cell); j <= Math.floor((r.y + r.h) / cell); j++) {
        for (let i = Math.floor(r.x / cell); i <= Math.floor((r.x + r.w) / cell); i++) this.evict(layer, tileKey(i, j));
      }
    }
    return true;
  }

  dispose(): void {
    this.layer = this.last = null;
    this.hide();
    this.element?.remove();
    this.element = this.scratch = this.tileScratch = null;
    this.spare.length = 0;
  }

  private hide(): void {
    if (!this.element || this.element.style.display === 'none') return;
    this.element.style.display = 'none';
    this.under.style.opacity = '';
  }

  /** Creates the layer's element and scratch canvas; false where the browser gives no 2D context. */
  private ready(): boolean {
    if (this.element) return this.scratch !== null && this.tileScratch !== null;
    const el = document.createElement('div');
    el.className = 'tg-pan-layer';
    el.setAttribute('aria-hidden', 'true');
    Object.assign(el.style, {
      position: 'absolute',
      left: '0',
      top: '0',
      width: '0',
      height: '0',
      pointerEvents: 'none',
      display: 'none',
      willChange: 'transform',
    });
    this.under.after(el);
    this.element = el;
    this.scratch = document.createElement('canvas').getContext('2d', context2dSettings(this.raster, false));
    this.tileScratch = document.createElement('canvas').getContext('2d', context2dSettings(this.raster, false));
    return this.scratch !== null && this.tileScratch !== null;
  }

  /** A new layer around the camera. */
  private start(key: FrameKey, camera: Camera): void {
    this.drop();
    this.layer = {
      key,
      td: Math.round(TILE_CSS * key.dpr),
      x: camera.x,
      y: camera.y,
      tiles: new Map(),
      nodes: new Map(),
    };
    this.starts++;
  }

  /**
   * Draws tiles: the scene once over the rectangle that holds them all (clipped to them),
   * then each tile's pixels into its canvas.
   */
  private drawTiles(
    layer: Layer,
    which: readonly [number, number][],
    camera: Camera,
    dpr: number,
    draw: SceneDraw,
  ): void {
    const td = layer.td;
    // one tile is drawn in a canvas of its size: what goes to the GPU is the whole scratch canvas
    const ctx = which.length === 1 ? this.tileScratch! : this.scratch!;
    const i0 = Math.min(...which.map((t) => t[0])),
      j0 = Math.min(...which.map((t) => t[1]));
    const cols = Math.max(...which.map((t) => t[0])) - i0 + 1,
      rows = Math.max(...which.map((t) => t[1])) - j0 + 1;
    const w = cols * td,
      h = rows * td;
    if (ctx.canvas.width < w || ctx.canvas.height < h) {
      ctx.canvas.width = Math.max(ctx.canvas.width, w);
      ctx.canvas.height = Math.max(ctx.canvas.height, h);
    }
    // the layer's device pixel (X, Y) shows the world point at layer + (X - view width / 2) / (zoom * dpr)
    const k = camera.zoom * dpr;
    const cam: Camera = {
      ...camera,
      x: layer.x + (i0 * td + w / 2 - (camera.width * dpr) / 2) / k,
      y: layer.y + (j0 * td + h / 2 - (camera.height * dpr) / 2) / k,
      width: w / dpr,
      height: h / dpr,
    };
    const whole = which.length === cols * rows;
    const damage = whole
      ? undefined
      : which.map(([i, j]) => ({ x: ((i - i0) * td) / dpr, y: ((j - j0) * td) / dpr, w: td / dpr, h: td / dpr }));
    ctx.save();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.beginPath();
    if (damage) for (const d of damage) ctx.rect(d.x * dpr, d.y * dpr, td, td);
    else ctx.rect(0, 0, w, h);
    ctx.clip();
    const shown = draw(ctx, cam, damage);
    ctx.restore();
    this.draws++;
    // the nodes found, moved to layer CSS px
    const ox = (i0 * td) / dpr,
      oy = (j0 * td) / dpr;
    for (const s of shown)
      layer.nodes.set(`${s.path.join('/')}|${s.id}`, {
        ...s,
        transform: { zoom: s.transform.zoom, x: s.transform.x + ox, y: s.transform.y + oy },
      });
    for (const [i, j] of which) {
      const tile = this.tileAt(layer, i, j, dpr);
      const sx = (i - i0) * td,
        sy = (j - j0) * td;
      tile.ctx.drawImage(ctx.canvas, sx, sy, td, td, 0, 0, td, td);
      this.tilesDrawn++;
    }
  }

  /** Draws a few of the missing tiles in the ring around the view, those the pan heads for first. */
  private drawAhead(
    layer: Layer,
    span: { i0: number; i1: number; j0: number; j1: number },
    motion: { x: number; y: number },
    camera: Camera,
    dpr: number,
    draw: SceneDraw,
  ): void {
    const ring: [number, number][] = [];
    for (let j = span.j0 - 1; j <= span.j1 + 1; j++) {
      for (let i = span.i0 - 1; i <= span.i1 + 1; i++) if (!layer.tiles.has(tileKey(i, j))) ring.push([i, j]);
    }
    if (!ring.length) return;
    // the view's centre a few frames on, in tiles
    const ahead = (12 * camera.zoom) / TILE_CSS;
    const cx = (span.i0 + span.i1 + 1) / 2 + motion.x * ahead,
      cy = (span.j0 + span.j1 + 1) / 2 + motion.y * ahead;
    ring.sort((a, b) => Math.hypot(a[0] + 0.5 - cx, a[1] + 0.5 - cy) - Math.hypot(b[0] + 0.5 - cx, b[1] + 0.5 - cy));
    const t0 = performance.now();
    for (const t of ring.slice(0, AHEAD_PER_FRAME)) {
      if (performance.now() - t0 > AHEAD_BUDGET_MS) break;
      this.drawTiles(layer, [t], camera, dpr, draw);
      this.ahead++;
    }
  }

  /** Tiles far from the view go back to the pool; over the byte budget, the farthest beyond the ring drawn ahead are freed. */
  private recycle(layer: Layer, span: { i0: number; i1: number; j0: number; j1: number }): void {
    // how many tiles (i, j) is out of the view, along the farther axis
    const away = (t: Tile) => Math.max(span.i0 - t.i, t.i - span.i1, span.j0 - t.j, t.j - span.j1, 0);
    for (const [key, t] of layer.tiles) if (away(t) > KEEP_RING) this.evict(layer, key);
    // the pool's tiles show nothing: they go first
    while (this.tileBytes > MAX_TILE_BYTES && this.spare.length) free(this.spare.pop()!);
    if (this.tileBytes <= MAX_TILE_BYTES) return;
    const far = [...layer.tiles].filter(([, t]) => away(t) > 1).sort((a, b) => away(b[1]) - away(a[1]));
    for (const [key] of far) {
      if (this.tileBytes <= MAX_TILE_BYTES) break;
      this.evict(layer, key);
    }
  }

  /** The bytes of texture the tiles hold, in the layer and the pool. */
  get tileBytes(): number {
    let n = 0;
    for (const t of this.layer?.tiles.values() ?? []) n += t.canvas.width * t.canvas.height * 4;
    for (const t of this.spare) n += t.canvas.width * t.canvas.height * 4;
    return n;
  }

  /** Forgets the layer: its tiles go back to the pool. */
  private drop(): void {
    if (this.layer) for (const t of this.layer.tiles.values()) this.putBack(t);
    this.layer = null;
  }

  /** Takes a tile out of the layer (if it is there) and back to the pool. */
  private evict(layer: Layer, key: string): void {
    const t = layer.tiles.get(key);
    if (!t) return;
    layer.tiles.delete(key);
    this.putBack(t);
  }

  /** A tile out of the layer goes to the pool, or is freed when the tiles already hold the byte budget. */
  private putBack(t: Tile): void {
    t.canvas.style.display = 'none';
    if (this.tileBytes + t.canvas.width * t.canvas.height * 4 <= MAX_TILE_BYTES) {
      this.spare.push(t);
      return;
    }
    free(t);
  }

  /** The canvas of tile (i, j), from the pool or new, placed in the layer. */
  private tileAt(layer: Layer, i: number, j: number, dpr: number): Tile {
    const td = layer.td;
    const key = tileKey(i, j);
    let t = layer.tiles.get(key) ?? this.spare.pop();
    if (!t) {
      const canvas = document.createElement('canvas');
      Object.assign(canvas.style, { position: 'absolute', display: 'none' });
      const ctx = canvas.getContext('2d', { alpha: false })!;
      // whole-pixel copies: no filtering, whatever the browser's default
      ctx.imageSmoothingEnabled = false;
      t = { canvas, ctx, i, j };
      this.element!.append(canvas);
    }
    if (t.canvas.width !== td || t.canvas.height !== td) {
      t.canvas.width = t.canvas.height = td;
      t.canvas.style.width = t.canvas.style.height = `${td / dpr}px`;
    }
    t.i = i;
    t.j = j;
    Object.assign(t.canvas.style, { left: `${(i * td) / dpr}px`, top: `${(j * td) / dpr}px`, display: 'block' });
    layer.tiles.set(key, t);
    return t;
  }

  /** The nodes the drawn tiles hold that are in view (as a frame drawn at the camera finds them), in screen px. */
  private shownIn(layer: Layer, ox: number, oy: number, camera: Camera): ShownNode[] {
    const view = inflate({ x: 0, y: 0, w: camera.width, h: camera.height }, nodeReach(camera.zoom) * camera.zoom);
    const shown: ShownNode[] = [];
    for (const s of layer.nodes.values()) {
      if (intersects(screenRect(s, ox, oy), view))
        shown.push({ ...s, transform: { zoom: s.transform.zoom, x: s.transform.x - ox, y: s.transform.y - oy } });
    }
    return shown;
  }
}

/** Gives a tile's canvas up: a zero-sized canvas gives its backing store back at once. */
function free(t: Tile): void {
  t.canvas.width = t.canvas.height = 0;
  t.canvas.remove();
}

/** A node's rectangle in layer CSS px, less (ox, oy). */
function screenRect(s: ShownNode, ox: number, oy: number): Rect {
  const r = s.layout.rect,
    t = s.transform;
  return { x: r.x * t.zoom + t.x - ox, y: r.y * t.zoom + t.y - oy, w: r.w * t.zoom, h: r.h * t.zoom };
}
