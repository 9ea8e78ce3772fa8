/**
 * Where a rendered preview is kept for the editor to draw (ctx.drawImage), re-used while
 * panning and zooming: an ImageBitmap snapshot of the GPU's drawing (no read-back), or a
 * small 2D canvas filled from read-back pixels where snapshots are not possible.
 */

import { context2dSettings } from '../canvasRaster';

/** A cached image the editor draws with ctx.drawImage. */
export interface PreviewSurface {
  /** The current image; a new object after each update, so read it when drawing. */
  readonly source: CanvasImageSource;
  /** Replaces the pixels; rows top to bottom, RGBA8, not premultiplied. */
  put(pixels: Uint8ClampedArray, width: number, height: number): void;
  /** Replaces the image by a GPU snapshot; the surface owns (and later closes) it. */
  putBitmap?(bitmap: ImageBitmap): void;
  /** Frees what the surface holds. */
  dispose?(): void;
}

/** Makes a surface. */
export type SurfaceFactory = () => PreviewSurface;

/**
 * The browser surface: an ImageBitmap when given one, else a 2D canvas filled with
 * putImageData (`cpu`: a canvas kept in CPU memory, for an editor that rasterizes on the
 * CPU; see render/canvasRaster.ts).
 */
export function createCanvasSurface(options: { readonly cpu?: boolean } = {}): PreviewSurface {
  let canvas: OffscreenCanvas | HTMLCanvasElement | null = null;
  let context: OffscreenCanvasRenderingContext2D | CanvasRenderingContext2D | null = null;
  let bitmap: ImageBitmap | null = null;
  const blank = () =>
    (canvas ??= typeof OffscreenCanvas !== 'undefined' ? new OffscreenCanvas(1, 1) : document.createElement('canvas'));
  return {
    get source(): CanvasImageSource {
      return bitmap ?? blank();
    },
    put(pixels, width, height) {
      bitmap?.close();
      bitmap = null;
      const c = blank();
      if (c.width !== width || c.height !== height || !context) {
        c.width = width;
        c.height = height;
        context = c.getContext('2d', context2dSettings(options.cpu ? 'cpu' : 'gpu')) as
          OffscreenCanvasRenderingContext2D | CanvasRenderingContext2D | null;
      }
      if (!context) return;
      context.putImageData(
        new ImageData(
          new Uint8ClampedArray(pixels.buffer as ArrayBuffer, pixels.byteOffset, pixels.byteLength),
          width,
          height,
        ),
        0,
        0,
      );
    },
    putBitmap(next) {
      bitmap?.close();
      bitmap = next;
    },
    dispose() {
      bitmap?.close();
      bitmap = null;
    },
  };
}

/** GL rows (bottom to top) as image rows (top to bottom). */
export function flipRows(pixels: Uint8Array, width: number, height: number): Uint8ClampedArray {
  const out = new Uint8ClampedArray(pixels.length);
  const stride = width * 4;
  for (let y = 0; y < height; y++)
    out.set(pixels.subarray((height - 1 - y) * stride, (height - y) * stride), y * stride);
  return out;
}
