/**
 * Float renders of a material program on any Device (Mesa EGL headless, WebGL2 in the
 * browser): the program drawn over a width x height image of the view in tiles, read back
 * as RGBA floats, rows top to bottom, so 16-bit maps and exact normals come back unrounded.
 * The export command and the editor's export dialog both render their maps through this.
 */
import type { Device, ProgramHandle, TargetFormat, TargetHandle, UniformInput } from '../render/Device';
import { shapeMesh } from '../render/shapes/shapeMesh';
import { viewUniforms, type SurfaceView } from '../render/surfaceView';

/** A linked material program and its parameter uniforms. */
export interface MaterialProgram {
  readonly program: ProgramHandle;
  readonly uniforms: Record<string, UniformInput>;
}

/** A Device, with the Mesa device's extras when it has them: targets without depth, reads into a strided buffer. */
export type FloatDevice = Device & {
  createTarget(
    width: number,
    height: number,
    format: TargetFormat | readonly TargetFormat[],
    depth?: boolean,
  ): TargetHandle;
  readPixelsInto?(
    target: TargetHandle,
    rect: readonly [number, number, number, number],
    dest: Float32Array | Uint8Array,
    rowLength: number,
    attachment?: number,
  ): void;
};

export interface FloatOptions {
  /** Plane only: cross-fade the slice with copies shifted by one slice size over the last half of each axis. */
  readonly tileable?: boolean;
  /** Clear colour of solids. */
  readonly background?: readonly [number, number, number, number];
  /** Largest tile edge; 1024 by default. */
  readonly tile?: number;
}

/** Draws `material` over a width x height image of `view` on `device` and returns its RGBA floats, rows top to bottom. */
export function renderFloats(
  device: FloatDevice,
  material: MaterialProgram,
  view: SurfaceView,
  width: number,
  height: number,
  options: FloatOptions = {},
): Float32Array {
  if (options.tileable && view.shape !== 'slice')
    throw new Error(`tileable needs the plane (got ${view.shape}): only the 2D slice can repeat`);
  const solid = view.shape !== 'slice';
  const edge = options.tile ?? 1024;
  const tileW = Math.min(width, edge, device.info.maxRenderbufferSize);
  const tileH = Math.min(height, edge, device.info.maxRenderbufferSize);
  const mesh = device.createMesh(shapeMesh(view.shape));
  const target = device.createTarget(tileW, tileH, 'rgba32f', solid);
  const image = new Float32Array(width * height * 4);
  const tile = options.tileable ? new Float32Array(tileW * tileH * 4) : null;
  const [rx, ry, rw, rh] = view.sliceRect ?? [0, 0, 1, 1];
  const shifts = options.tileable
    ? [
        [0, 0],
        [1, 0],
        [0, 1],
        [1, 1],
      ]
    : [[0, 0]];
  const read = (rect: readonly [number, number, number, number], dest: Float32Array, rowLength: number) => {
    if (device.readPixelsInto) return device.readPixelsInto(target, rect, dest, rowLength);
    const got = device.readPixels(target, rect) as Float32Array;
    const [, , w, h] = rect;
    for (let r = 0; r < h; r++) dest.set(got.subarray(r * w * 4, (r + 1) * w * 4), r * rowLength * 4);
  };
  try {
    for (let glY = 0; glY < height; glY += tileH) {
      for (let x = 0; x < width; x += tileW) {
        const cols = Math.min(tileW, width - x);
        const rows = Math.min(tileH, height - glY);
        for (const [i, j] of shifts) {
          const shifted: SurfaceView = options.tileable
            ? { ...view, sliceRect: [rx - i * rw, ry - j * rh, rw, rh] }
            : view;
          device.draw({
            program: material.program,
            mesh,
            target,
            uniforms: { ...material.uniforms, ...viewUniforms(shifted, width, height, [x, glY, cols, rows]) },
            viewport: [0, 0, cols, rows],
            clear: solid ? (options.background ?? [0, 0, 0, 0]) : undefined,
            depthTest: solid,
          });
          if (!tile) {
            // Straight into the image, GL's rows bottom to top; flipped once at the end.
            read([0, 0, cols, rows], image.subarray((glY * width + x) * 4), width);
            continue;
          }
          read([0, 0, cols, rows], tile, cols);
          for (let r = 0; r < rows; r++) {
            const gy = glY + r;
            const wy = fade((gy + 0.5) / height);
            const out = (height - 1 - gy) * width; // rows top to bottom
            for (let c = 0; c < cols; c++) {
              const wx = fade((x + c + 0.5) / width);
              const w = (i ? wx : 1 - wx) * (j ? wy : 1 - wy);
              const s = (r * cols + c) * 4;
              const d = (out + x + c) * 4;
              for (let ch = 0; ch < 4; ch++) image[d + ch] += w * tile[s + ch];
            }
          }
        }
      }
    }
  } finally {
    device.deleteTarget(target);
    device.deleteMesh(mesh);
  }
  if (!tile) flipRows(image, width, height);
  return image;
}

/** Reverses the order of an RGBA float image's rows in place. */
function flipRows(image: Float32Array, width: number, height: number): void {
  const row = width * 4;
  const temp = new Float32Array(row);
  for (let top = 0, bottom = height - 1; top < bottom; top++, bottom--) {
    temp.set(image.subarray(top * row, (top + 1) * row));
    image.copyWithin(top * row, bottom * row, (bottom + 1) * row);
    image.set(temp, bottom * row);
  }
}

/** smoothstep over the last half of the axis: the weight of the copy shifted by one slice. */
function fade(t: number): number {
  const s = Math.min(1, Math.max(0, (t - 0.5) / 0.5));
  return s * s * (3 - 2 * s);
}
