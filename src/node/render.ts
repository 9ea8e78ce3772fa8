/**
 * render() and renderToPng(): a graph as an RGBA8 image of any size up to 16384x16384
 * (and beyond, tile by tile), through the shared Mesa device.
 */
import type { Writable } from 'node:stream';
import type { CompileTarget } from '../compiler/types';
import type { GraphDocument, TextureTransform } from '../graph/types';
import type { SurfaceMesh } from '../mesh/surfaceMesh';
import { displacesMesh } from '../render/meshDisplacement';
import type { OrbitCamera } from '../render/OrbitCamera';
import { shapeProblem, type Shape } from '../render/shapes/shapeMesh';

export { SHAPES, shapeProblem, type Shape } from '../render/shapes/shapeMesh';
import type { SurfaceView } from '../render/surfaceView';
import { compileView } from './compileView';
import { PngWriter } from './PngWriter';
import { renderStrips, type StripJob, type StripOptions } from './renderStrips';
import { sharedDevice } from './sharedDevice';
import { TexgraphError } from './TexgraphError';

/** What to render. */
export interface RenderOptions {
  readonly width: number;
  readonly height: number;
  /** 'slice' (the 2D slice, default) or a solid under the orbit camera. */
  readonly shape?: Shape;
  /**
   * A user's mesh (readMesh, readMeshFile) drawn instead of a shape: framed, lit as the
   * solids, displaced when dense enough (MIN_DISPLACEMENT_DENSITY). Not with shape 'slice'.
   */
  readonly mesh?: SurfaceMesh;
  /** Where the texture sits on `mesh`; the document's mesh.transform when absent. */
  readonly meshTransform?: TextureTransform;
  /** tg_time in seconds; 0 when absent. */
  readonly time?: number;
  /** The graph output (default) or one node's port. */
  readonly target?: CompileTarget;
  /** Plane only: make the image repeat seamlessly (see renderStrips). */
  readonly tileable?: boolean;
  readonly camera?: OrbitCamera;
  /** Plane only: the texture-space rectangle shown, [0, 0, 1, 1] by default. */
  readonly sliceRect?: readonly [number, number, number, number];
  /** Behind solids; transparent when absent. */
  readonly background?: readonly [number, number, number, number];
  /** Called as tiles finish, with the pixels done so far and the image's pixel count. */
  readonly onProgress?: (done: number, total: number) => void;
  readonly tileSize?: number;
}

/** An RGBA8 image, rows top to bottom. */
export interface Image {
  readonly width: number;
  readonly height: number;
  readonly data: Uint8Array;
}

/** Largest width x height accepted: GL limits tiles, not images, but a PNG row must stay addressable. */
const MAX_SIZE = 65536;

function job(doc: GraphDocument, options: RenderOptions): StripJob {
  const { width, height } = options;
  for (const [name, v] of [
    ['width', width],
    ['height', height],
  ] as const) {
    if (!Number.isInteger(v) || v < 1 || v > MAX_SIZE)
      throw new TexgraphError(`${name} must be a whole number from 1 to ${MAX_SIZE}, got ${v}`);
  }
  const problem = options.shape === undefined ? null : shapeProblem(options.shape);
  if (problem) throw new TexgraphError(problem);
  if (options.mesh && options.shape !== undefined)
    throw new TexgraphError(
      `a mesh is drawn instead of a shape: give mesh or shape, not both (got shape ${options.shape})`,
    );
  if (options.mesh && options.tileable)
    throw new TexgraphError('a mesh cannot be tileable: only the 2D slice can repeat');
  const shape = options.mesh ? 'sphere' : (options.shape ?? 'slice');
  if (options.tileable && shape !== 'slice')
    throw new TexgraphError(`--tileable needs --shape slice (got ${shape}): only the 2D slice can repeat`);
  const transform = options.meshTransform ?? doc.mesh?.transform;
  const view: SurfaceView = {
    shape,
    ...(options.mesh
      ? { mesh: { mesh: options.mesh, displace: displacesMesh(options.mesh), ...(transform ? { transform } : {}) } }
      : {}),
    time: options.time ?? 0,
    ...(options.camera ? { camera: options.camera } : {}),
    ...(options.sliceRect ? { sliceRect: options.sliceRect } : {}),
  };
  const compiled = compileView(doc, view, options.target);
  return {
    program: compiled.program,
    uniforms: compiled.uniforms,
    view,
    width,
    height,
    tileable: options.tileable,
    background: options.background,
  };
}

function stripOptions(options: RenderOptions): StripOptions {
  return { onProgress: options.onProgress, tileSize: options.tileSize };
}

/** The largest image render() holds in memory: 16384x16384 RGBA8. Larger ones stream through renderToPng. */
export const MAX_MEMORY_IMAGE_BYTES = 2 ** 30;

/** Renders into memory (keep it for sizes that fit: 4 bytes per pixel, at most MAX_MEMORY_IMAGE_BYTES). */
export async function render(doc: GraphDocument, options: RenderOptions): Promise<Image> {
  // Checked before compiling: a size that cannot be held fails at once, with what to do instead.
  const bytes = options.width * options.height * 4;
  if (Number.isFinite(bytes) && bytes > MAX_MEMORY_IMAGE_BYTES) {
    throw new TexgraphError(
      `a ${options.width}x${options.height} image needs ${(bytes / 2 ** 30).toFixed(1)} GiB in memory, more than render() holds (${MAX_MEMORY_IMAGE_BYTES / 2 ** 30} GiB, 16384x16384); use renderToPng, which streams any size up to ${MAX_SIZE}x${MAX_SIZE} in strips`,
    );
  }
  const j = job(doc, options);
  const { width, height } = j;
  const data = new Uint8Array(width * height * 4);
  const stride = width * 4;
  await renderStrips(
    sharedDevice(),
    j,
    (strip, top, rows) => {
      for (let r = 0; r < rows; r++)
        data.set(strip.subarray((rows - 1 - r) * stride, (rows - r) * stride), (top + r) * stride);
    },
    stripOptions(options),
  );
  return { width, height, data };
}

/**
 * Strips of 4 MiB for PNGs (512 rows at 2048 wide): zlib compresses one on its thread while
 * the next renders, and only the last strip's deflate is left after the render.
 */
const PNG_STRIP_BYTES = 4 * 1024 * 1024;

/**
 * Renders straight into a PNG stream, strip by strip: memory stays bounded by a few
 * strips (32 MiB each at most) whatever the size. Ends `out`.
 */
export async function renderToPng(
  doc: GraphDocument,
  out: Writable,
  options: RenderOptions & { readonly level?: number },
): Promise<void> {
  const j = job(doc, options);
  const writer = new PngWriter(out, j.width, j.height, { level: options.level });
  const strips = { maxStripBytes: PNG_STRIP_BYTES, ...stripOptions(options) };
  await renderStrips(sharedDevice(), j, (strip, _top, rows) => writer.writeRows(strip, rows, 'bottom-up'), strips);
  await writer.end();
}
