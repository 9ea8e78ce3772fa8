/**
 * Draws an image in tiles and hands it over in horizontal strips, top strip first,
 * so images larger than GL_MAX_RENDERBUFFER_SIZE render and a PNG encoder can consume
 * them without the whole image in memory. Each tile is the same draw with a different
 * tg_tile transform, so tiled and untiled renders give the same pixels.
 */
import type { MeshHandle, ProgramHandle, TargetFormat, TargetHandle, UniformInput } from '../render/Device';
import { shapeMesh, type Shape } from '../render/shapes/shapeMesh';
import { surfaceMeshData } from '../render/shapes/surfaceMeshData';
import { viewUniforms, type SurfaceView } from '../render/surfaceView';
import type { EglDevice } from './EglDevice';

/** What to draw: a linked program (vertex stage from viewVertexShader) and its parameter uniforms. */
export interface StripJob {
  readonly program: ProgramHandle;
  readonly uniforms: Readonly<Record<string, UniformInput>>;
  readonly view: SurfaceView;
  readonly width: number;
  readonly height: number;
  /**
   * Plane only: cross-fade the slice with copies shifted by one slice width/height over
   * the last half of each axis, so the image repeats seamlessly (C1 at the seams).
   */
  readonly tileable?: boolean;
  /** Clear colour behind solids; transparent black when absent. */
  readonly background?: readonly [number, number, number, number];
}

/** Tiling and progress options. */
export interface StripOptions {
  /** Largest tile edge; default 2048 (1024 for tileable renders, which read floats). */
  readonly tileSize?: number;
  /** Upper bound on one strip's bytes; default 32 MiB (a PNG encoder may hold two more strips' worth). */
  readonly maxStripBytes?: number;
  /** Called after each tile with the pixels done so far. */
  readonly onProgress?: (done: number, total: number) => void;
}

/** Receives `rows` image rows starting at image row `top`, laid out bottom row first (as GL reads). */
export type StripSink = (strip: Uint8Array, top: number, rows: number) => void | Promise<void>;

/** Meshes and the last tile target of a device, kept between renders (a golden run renders hundreds). */
interface Resources {
  readonly meshes: Map<Shape, MeshHandle>;
  target: { readonly key: string; readonly handle: TargetHandle } | null;
}
const resources = new WeakMap<EglDevice, Resources>();

function resourcesOf(device: EglDevice): Resources {
  let r = resources.get(device);
  if (!r) resources.set(device, (r = { meshes: new Map(), target: null }));
  return r;
}

function meshFor(device: EglDevice, shape: Shape): MeshHandle {
  const r = resourcesOf(device);
  let mesh = r.meshes.get(shape);
  if (!mesh) r.meshes.set(shape, (mesh = device.createMesh(shapeMesh(shape))));
  return mesh;
}

/** The tile target, reused while size, format and depth stay the same; one is kept per device. */
function targetFor(
  device: EglDevice,
  width: number,
  height: number,
  format: TargetFormat,
  depth: boolean,
): TargetHandle {
  const r = resourcesOf(device);
  const key = `${width}x${height}:${format}:${depth}`;
  if (r.target?.key === key) return r.target.handle;
  if (r.target) device.deleteTarget(r.target.handle);
  r.target = null;
  const handle = device.createTarget(width, height, format, depth);
  r.target = { key, handle };
  return handle;
}

/** Renders `job` strip by strip into `sink`; see the file comment. */
export async function renderStrips(
  device: EglDevice,
  job: StripJob,
  sink: StripSink,
  options: StripOptions = {},
): Promise<void> {
  const { width, height } = job;
  if (job.tileable && job.view.shape !== 'slice')
    throw new Error(`--tileable needs --shape slice (got ${job.view.shape}): only the 2D slice can repeat.`);
  const maxTile = Math.min(device.info.maxRenderbufferSize, options.tileSize ?? (job.tileable ? 1024 : 2048));
  const tileW = Math.min(width, maxTile);
  const maxStrip = options.maxStripBytes ?? 32 * 1024 * 1024;
  const tileH = Math.max(1, Math.min(height, maxTile, Math.floor(maxStrip / (width * 4))));
  // A user's mesh is uploaded for this render only: it can be large, and the next render may not use it.
  const own = job.view.mesh ? device.createMesh(surfaceMeshData(job.view.mesh.mesh)) : null;
  try {
    await drawStrips(device, job, own ?? meshFor(device, job.view.shape), sink, { tileW, tileH }, options);
  } finally {
    if (own) device.deleteMesh(own);
  }
}

async function drawStrips(
  device: EglDevice,
  job: StripJob,
  mesh: MeshHandle,
  sink: StripSink,
  { tileW, tileH }: { readonly tileW: number; readonly tileH: number },
  options: StripOptions,
): Promise<void> {
  const { width, height } = job;
  // Only solids need a depth buffer; the plane skips its memory and clears.
  const target = targetFor(device, tileW, tileH, job.tileable ? 'rgba32f' : 'rgba8', job.view.shape !== 'slice');
  const strip = new Uint8Array(width * tileH * 4);
  const floats = job.tileable ? [0, 1, 2, 3].map(() => new Float32Array(tileW * tileH * 4)) : [];
  let done = 0;
  for (let top = 0; top < height; top += tileH) {
    const rows = Math.min(tileH, height - top);
    const glY = height - top - rows;
    for (let x = 0; x < width; x += tileW) {
      const cols = Math.min(tileW, width - x);
      const tile = [x, glY, cols, rows] as const;
      const dest = strip.subarray(x * 4);
      if (job.tileable) drawTileable(device, job, mesh, target, tile, floats, dest);
      else {
        drawTile(device, job, mesh, target, tile, job.view);
        device.readPixelsInto(target, [0, 0, cols, rows], dest, width);
      }
      done += cols * rows;
      options.onProgress?.(done, width * height);
    }
    await sink(strip, top, rows);
  }
}

function drawTile(
  device: EglDevice,
  job: StripJob,
  mesh: { id: number },
  target: TargetHandle,
  tile: readonly [number, number, number, number],
  view: SurfaceView,
): void {
  const solid = view.shape !== 'slice';
  device.draw({
    program: job.program,
    mesh,
    target,
    uniforms: { ...job.uniforms, ...viewUniforms(view, job.width, job.height, tile) },
    viewport: [0, 0, tile[2], tile[3]],
    clear: solid ? (job.background ?? [0, 0, 0, 0]) : undefined,
    depthTest: solid,
  });
}

/** smoothstep(1 - BAND, 1, t): the weight of the shifted copy along one axis. */
const BAND = 0.5;
function fade(t: number): number {
  const s = Math.min(1, Math.max(0, (t - (1 - BAND)) / BAND));
  return s * s * (3 - 2 * s);
}

/**
 * T(u, v) = sum over the four copies f(u - i, v - j) weighted by fade: at u = 1 the
 * weight is all on f(u - 1) = f(0), and fade' = 0 at both ends, so value and slope match
 * across the seam. Blended in float, then rounded as GL rounds to 8 bits.
 */
function drawTileable(
  device: EglDevice,
  job: StripJob,
  mesh: { id: number },
  target: TargetHandle,
  tile: readonly [number, number, number, number],
  floats: Float32Array[],
  dest: Uint8Array,
): void {
  const [x0, y0, cols, rows] = tile;
  const [rx, ry, rw, rh] = job.view.sliceRect ?? [0, 0, 1, 1];
  const shifts = [
    [0, 0],
    [1, 0],
    [0, 1],
    [1, 1],
  ];
  shifts.forEach(([i, j], k) => {
    drawTile(device, job, mesh, target, tile, { ...job.view, sliceRect: [rx - i * rw, ry - j * rh, rw, rh] });
    device.readPixelsInto(target, [0, 0, cols, rows], floats[k], cols);
  });
  for (let r = 0; r < rows; r++) {
    const wy = fade((y0 + r + 0.5) / job.height);
    for (let c = 0; c < cols; c++) {
      const wx = fade((x0 + c + 0.5) / job.width);
      const w = [(1 - wx) * (1 - wy), wx * (1 - wy), (1 - wx) * wy, wx * wy];
      const s = (r * cols + c) * 4;
      const d = (r * job.width + c) * 4;
      for (let ch = 0; ch < 4; ch++) {
        const v =
          w[0] * floats[0][s + ch] + w[1] * floats[1][s + ch] + w[2] * floats[2][s + ch] + w[3] * floats[3][s + ch];
        dest[d + ch] = Math.round(Math.min(1, Math.max(0, v)) * 255);
      }
    }
  }
}
