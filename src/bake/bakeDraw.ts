/**
 * The bake's draws on any Device (Mesa EGL headless, WebGL2 in the browser): a program drawn
 * over the size x size atlas in tiles (the UV draw of bakeShaders.ts), read back as RGBA
 * floats, or as a coverage mask, rows top to bottom (the image's top row at glTF's v = 0).
 */
import type { FloatDevice, MaterialProgram } from '../export/renderFloats';
import type { MeshHandle, ProgramHandle, TargetHandle, UniformInput } from '../render/Device';
import { tileTransform } from '../render/surfaceView';

/** A mesh on the device and the uniforms placing it in texture space (bakeGeometryUniforms). */
export interface BakeGeometry {
  readonly mesh: MeshHandle;
  readonly uniforms: Readonly<Record<string, UniformInput>>;
}

/** The uniforms of the bake's vertex stage for a column-major object-to-texture-space matrix (uniform scale and rotation). */
export function bakeGeometryUniforms(textureSpace: ArrayLike<number>): Record<string, UniformInput> {
  const m = Array.from(textureSpace);
  if (m.length !== 16) throw new RangeError(`the texture-space matrix needs 16 numbers, got ${m.length}`);
  // The inverse transpose of the upper 3x3 carries normals (cofactor matrix; its scale does not matter).
  const a = (c: number, r: number) => m[c * 4 + r];
  const cof = (c: number, r: number) => {
    const c1 = (c + 1) % 3,
      c2 = (c + 2) % 3,
      r1 = (r + 1) % 3,
      r2 = (r + 2) % 3;
    return a(c1, r1) * a(c2, r2) - a(c1, r2) * a(c2, r1);
  };
  const normalMatrix: number[] = [];
  for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) normalMatrix.push(cof(c, r));
  return {
    tg_textureSpace: { type: 'mat4', value: m },
    tg_normalMatrix: { type: 'mat3', value: normalMatrix },
  };
}

/** Largest tile edge of a bake; 1024 like the set's float renders. */
const TILE = 1024;

/** Draws `program` over the whole atlas tile by tile, calling `read` after each tile with its GL rectangle. */
function eachTile(
  device: FloatDevice,
  program: ProgramHandle,
  uniforms: Readonly<Record<string, UniformInput>>,
  geometry: BakeGeometry,
  target: TargetHandle,
  size: number,
  read: (x: number, glY: number, cols: number, rows: number) => void,
): void {
  for (let glY = 0; glY < size; glY += target.height) {
    for (let x = 0; x < size; x += target.width) {
      const cols = Math.min(target.width, size - x);
      const rows = Math.min(target.height, size - glY);
      device.draw({
        program,
        mesh: geometry.mesh,
        target,
        uniforms: {
          ...uniforms,
          ...geometry.uniforms,
          tg_tile: { type: 'vec4', value: tileTransform(size, size, [x, glY, cols, rows]) },
        },
        viewport: [0, 0, cols, rows],
        clear: [0, 0, 0, 0],
        depthTest: false,
      });
      read(x, glY, cols, rows);
    }
  }
}

const tileEdge = (device: FloatDevice, size: number) => Math.min(size, TILE, device.info.maxRenderbufferSize);

/** The material's RGBA floats over the size x size atlas (0 outside every triangle), rows top to bottom. */
export function bakeFloats(
  device: FloatDevice,
  material: MaterialProgram,
  geometry: BakeGeometry,
  size: number,
  time = 0,
): Float32Array {
  const edge = tileEdge(device, size);
  const target = device.createTarget(edge, edge, 'rgba32f', false);
  const image = new Float32Array(size * size * 4);
  const uniforms = { ...material.uniforms, tg_time: { type: 'float' as const, value: time } };
  try {
    eachTile(device, material.program, uniforms, geometry, target, size, (x, glY, cols, rows) => {
      const rect = [0, 0, cols, rows] as const;
      // GL's rows bottom to top, row glY + r of the atlas is the image's row size - 1 - glY - r.
      if (device.readPixelsInto) {
        device.readPixelsInto(target, rect, image.subarray((glY * size + x) * 4), size);
        return;
      }
      const got = device.readPixels(target, rect) as Float32Array;
      for (let r = 0; r < rows; r++)
        image.set(got.subarray(r * cols * 4, (r + 1) * cols * 4), ((glY + r) * size + x) * 4);
    });
  } finally {
    device.deleteTarget(target);
  }
  flipRows(image, size * 4, size);
  return image;
}

/** 1 for each texel some triangle covers, else 0, rows top to bottom; `program` links BAKE_VERTEX_SHADER with COVERAGE_FRAGMENT_SHADER. */
export function bakeCoverage(
  device: FloatDevice,
  program: ProgramHandle,
  geometry: BakeGeometry,
  size: number,
): Uint8Array {
  const edge = tileEdge(device, size);
  const target = device.createTarget(edge, edge, 'rgba8', false);
  const covered = new Uint8Array(size * size);
  try {
    eachTile(device, program, {}, geometry, target, size, (x, glY, cols, rows) => {
      const got = device.readPixels(target, [0, 0, cols, rows]);
      for (let r = 0; r < rows; r++) {
        const out = (size - 1 - glY - r) * size + x;
        for (let c = 0; c < cols; c++) covered[out + c] = got[(r * cols + c) * 4 + 3] > 0 ? 1 : 0;
      }
    });
  } finally {
    device.deleteTarget(target);
  }
  return covered;
}

/** Reverses the order of an image's rows in place (`row` values per row). */
function flipRows(image: Float32Array, row: number, height: number): void {
  const temp = new Float32Array(row);
  for (let top = 0, bottom = height - 1; top < bottom; top++, bottom--) {
    temp.set(image.subarray(top * row, (top + 1) * row));
    image.copyWithin(top * row, bottom * row, (bottom + 1) * row);
    image.set(temp, bottom * row);
  }
}
