/**
 * Far-away previews drawn from one atlas canvas. Drawing hundreds of separate preview
 * images is one texture per image per frame; copying each into a slot of a shared canvas
 * when it changes lets the browser batch the far-zoom frame into a few draws from one
 * texture (this is what keeps panning a 500-node graph smooth).
 */
import { context2dSettings, type CanvasRaster } from '../../render/canvasRaster';

const SLOT = 48;
const SIDE = 32; // slots per row: a 1536 x 1536 canvas

/** A preview image with the version that says when its pixels changed. */
export interface VersionedPicture {
  readonly source: CanvasImageSource;
  readonly version?: number;
}

export class ThumbnailAtlas {
  private readonly canvas: HTMLCanvasElement;
  private readonly ctx: CanvasRenderingContext2D;
  private readonly slots = new Map<string, { index: number; version: number | undefined; source: CanvasImageSource }>();
  private next = 0;

  constructor(raster: CanvasRaster = 'gpu') {
    this.canvas = document.createElement('canvas');
    this.canvas.width = this.canvas.height = SLOT * SIDE;
    this.ctx = this.canvas.getContext('2d', context2dSettings(raster))!;
  }

  /** Draws `pic` (known by `key`) into the world rectangle, through its atlas slot. */
  draw(
    ctx: CanvasRenderingContext2D,
    key: string,
    pic: VersionedPicture,
    x: number,
    y: number,
    w: number,
    h: number,
  ): void {
    let slot = this.slots.get(key);
    if (!slot) {
      if (this.next >= SIDE * SIDE) {
        // full: start over; slots refill as previews are drawn
        this.slots.clear();
        this.next = 0;
      }
      slot = { index: this.next++, version: undefined, source: pic.source };
      this.slots.set(key, slot);
      slot.version = -1;
    }
    const sx = (slot.index % SIDE) * SLOT,
      sy = Math.floor(slot.index / SIDE) * SLOT;
    if (slot.version !== pic.version || slot.source !== pic.source || pic.version === undefined) {
      this.ctx.clearRect(sx, sy, SLOT, SLOT);
      this.ctx.drawImage(pic.source, sx, sy, SLOT, SLOT);
      slot.version = pic.version;
      slot.source = pic.source;
    }
    ctx.drawImage(this.canvas, sx, sy, SLOT, SLOT, x, y, w, h);
  }
}

const atlases = new Map<CanvasRaster, ThumbnailAtlas>();
const rasterOf = new WeakMap<CanvasRenderingContext2D, CanvasRaster>();

/**
 * The atlas for the canvases of `ctx`'s raster (one per raster, shared by every editor on
 * the page): a GPU atlas drawn into a CPU canvas would move that canvas to the GPU.
 */
export function atlasFor(ctx: CanvasRenderingContext2D): ThumbnailAtlas {
  let raster = rasterOf.get(ctx);
  if (!raster) {
    raster = ctx.getContextAttributes?.().willReadFrequently ? 'cpu' : 'gpu';
    rasterOf.set(ctx, raster);
  }
  let atlas = atlases.get(raster);
  if (!atlas) atlases.set(raster, (atlas = new ThumbnailAtlas(raster)));
  return atlas;
}
