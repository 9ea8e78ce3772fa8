/**
 * Renders the graph output to a PNG of any size through an offscreen target on the shared
 * WebGL2 device: the 2D view's picture (same shader, same slice mapping as the main
 * preview's 2D view), drawn in tiles so a large export never holds the GPU for one long
 * draw and the page keeps repainting between tiles.
 */
import { compile } from '../compiler/compile';
import { encodePng } from './encodePng';
import type { GraphDocument } from '../graph/types';
import type { Device, TargetHandle } from '../render/Device';
import { squareTexelSlice } from '../render/preview/squareTexelSlice';
import { sliceMesh } from '../render/shapes/sliceMesh';
import { viewUniforms } from '../render/surfaceView';
import { uniformInputs } from '../render/uniformInputs';
import { sliceVertexShader } from '../render/vertexShaders';

/** What part of the texture an export shows. */
export interface PngView {
  /** The texture rectangle the 2D view is centred on (MainPreview.slice); [0, 0, 1, 1] by default. */
  readonly slice?: readonly [number, number, number, number];
  /** tg_time in seconds; 0 by default. */
  readonly time?: number;
  /** Tile side in pixels; 1024 by default. */
  readonly tile?: number;
}

/** RGBA8 pixels of `doc` rendered at width x height, top row first, or an error message saying why not. */
export async function renderPixels(
  device: Device,
  doc: GraphDocument,
  width: number,
  height: number,
  view: PngView = {},
): Promise<Uint8ClampedArray | string> {
  if (!(Number.isInteger(width) && Number.isInteger(height) && width >= 1 && height >= 1))
    return `${width}x${height} is not a size in whole pixels; choose a width and height of at least 1`;
  const result = compile(doc);
  const error = result.diagnostics.find((d) => d.severity === 'error');
  if (!result.source || error)
    return `the graph does not compile: ${error?.message ?? 'no output'}; fix the errors shown on the nodes first`;
  const max = device.info.maxRenderbufferSize;
  if (width > max || height > max)
    return `${width}x${height} is larger than this GPU allows (${max}x${max}); choose a smaller size`;
  const made = device.createProgram(sliceVertexShader(), result.source);
  if (!made.ok) return `the GPU refused the shader: ${made.error.log.split('\n')[0]}`;
  const mesh = device.createMesh(sliceMesh());
  let target: TargetHandle | null = null;
  try {
    target = device.createTarget(width, height, 'rgba8');
    const rect = squareTexelSlice(view.slice ?? [0, 0, 1, 1], width, height);
    const uniforms = uniformInputs(result.uniforms);
    const side = Math.max(64, view.tile ?? 1024);
    for (let y = 0; y < height; y += side) {
      for (let x = 0; x < width; x += side) {
        const tile: [number, number, number, number] = [x, y, Math.min(side, width - x), Math.min(side, height - y)];
        const tileUniforms = viewUniforms(
          { shape: 'slice', sliceRect: rect, time: view.time ?? 0 },
          width,
          height,
          tile,
        );
        device.draw({
          program: made.program,
          mesh,
          target,
          uniforms: { ...uniforms, ...tileUniforms },
          viewport: tile,
          clear: [0, 0, 0, 1],
        });
        // let the page paint between tiles of a large export
        if (width * height > side * side) await new Promise((r) => setTimeout(r, 0));
      }
    }
    const pixels = device.readPixels(target) as Uint8Array;
    const out = new Uint8ClampedArray(width * height * 4);
    const row = width * 4;
    // GL rows run bottom to top
    for (let y = 0; y < height; y++) out.set(pixels.subarray((height - 1 - y) * row, (height - y) * row), y * row);
    return out;
  } finally {
    if (target) device.deleteTarget(target);
    device.deleteMesh(mesh);
    device.deleteProgram(made.program);
  }
}

/** A PNG blob of `doc` rendered at width x height (see renderPixels), or an error message saying why not. */
export async function renderPng(
  device: Device,
  doc: GraphDocument,
  width: number,
  height: number,
  view: PngView = {},
): Promise<Blob | string> {
  const pixels = await renderPixels(device, doc, width, height, view);
  if (typeof pixels === 'string') return pixels;
  return new Blob([(await encodePng(pixels, width, height)) as Uint8Array<ArrayBuffer>], { type: 'image/png' });
}
