/**
 * Where the editor's 2D canvases rasterize. Browsers put a 2D canvas on the GPU; on a
 * software GPU (SwiftShader, llvmpipe) that is the CPU emulating a GPU, and paths and
 * text cost hundreds of times what Skia's CPU rasterizer spends on them (500 wires: about
 * 230 ms against 11 ms in Chromium on SwiftShader). There the editor asks for CPU canvases
 * (willReadFrequently) and keeps node previews as CPU pixels, because Chromium moves a
 * CPU canvas back to the GPU as soon as a GPU image is drawn into it.
 */

/** 'cpu': canvases rasterized by the CPU; 'gpu': the browser's default (accelerated). */
export type CanvasRaster = 'cpu' | 'gpu';

const SOFTWARE_RENDERERS = /swiftshader|llvmpipe|softpipe|software|basic render/i;

/** The raster for a WebGL renderer string (UNMASKED_RENDERER_WEBGL); 'gpu' when unknown. */
export function canvasRasterFor(renderer: string | null | undefined): CanvasRaster {
  return renderer && SOFTWARE_RENDERERS.test(renderer) ? 'cpu' : 'gpu';
}

/** The settings of a 2D context for `raster`. */
export function context2dSettings(raster: CanvasRaster, alpha = true): CanvasRenderingContext2DSettings {
  return raster === 'cpu' ? { alpha, willReadFrequently: true } : { alpha };
}
