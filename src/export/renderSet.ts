/**
 * A texture set's maps from one draw per tile (setLayout.ts), on any Device and any
 * geometry: the geometry says what is drawn (the slice today; a mesh's UV atlas for a bake)
 * and whether its normals come from neighbouring texels. The draw is tiled, each attachment
 * read back (bytes straight into the image), and the maps' samples decoded from them.
 */
import type { MaterialChannel } from '../compiler/material';
import type { MeshData, TargetHandle, UniformInput } from '../render/Device';
import { sliceMesh } from '../render/shapes/sliceMesh';
import { viewUniforms, type PixelRect, type SurfaceView } from '../render/surfaceView';
import type { MapId, MapSpec } from './maps';
import type { FloatDevice, MaterialProgram } from './renderFloats';
import { decodeSet, setLayout, type SetLayout } from './setLayout';

/** What a set is drawn on. */
export interface SetGeometry {
  readonly mesh: MeshData;
  /** The draws summed into the image: one, or a tileable slice's four shifted copies. */
  readonly layers: readonly SetLayer[];
  /**
   * Texture-space size of a pixel [x, y] on a flat geometry with normal +Z whose pixel
   * neighbours are neighbouring points along +x and +y (the slice): the mesh then also
   * covers a one-pixel border around any tile, and normals come from the height's central
   * differences between neighbouring pixels. Absent: normals from the shader's exact gradient.
   */
  readonly texel?: readonly [number, number];
  /** Clear to this and depth-test (a solid); absent: no clear, no depth. */
  readonly background?: readonly [number, number, number, number];
}

export interface SetLayer {
  /** Uniforms that place pixels `tile` (GL rows, bottom up) of a width x height image in the viewport. */
  uniforms(width: number, height: number, tile: PixelRect): Record<string, UniformInput>;
  /** The layer's weight per pixel column and GL row (width and height entries); absent: 1. */
  readonly weight?: { readonly x: Float32Array; readonly y: Float32Array };
}

/** Builds the set's program: the material for `channels` (the bump left to the caller when `bumpByCaller`) with `main`. */
export type SetProgram = (
  channels: readonly MaterialChannel[],
  main: string,
  bumpByCaller: boolean,
) => MaterialProgram | Promise<MaterialProgram>;

export interface SetRenderOptions {
  /** Largest tile edge; 1024 by default. */
  readonly tile?: number;
}

/** The samples of every map in `maps` (encodeMap's form), size x size, from one draw per tile. */
export async function renderSetMaps(
  device: FloatDevice,
  program: SetProgram,
  geometry: SetGeometry,
  maps: readonly MapSpec[],
  size: number,
  options: SetRenderOptions = {},
): Promise<Map<MapId, Uint8Array | Uint16Array>> {
  // Layers summed with weights are summed as floats and rounded once.
  const single = geometry.layers.length === 1 && !geometry.layers[0].weight;
  const layout = setLayout(maps, { texelNormals: geometry.texel !== undefined, floatsOnly: !single });
  const material = await program(layout.channels, layout.main, layout.texelNormals);
  const images = drawSet(device, material, geometry, layout, size, size, options.tile ?? 1024);
  return decodeSet(layout, images, size, size);
}

/** The 2D slice of `view` as a set's geometry, `tileable`: cross-faded with copies shifted by one slice. */
export function sliceGeometry(view: SurfaceView, width: number, height: number, tileable: boolean): SetGeometry {
  if (view.shape !== 'slice') throw new Error(`sliceGeometry needs the slice, got ${view.shape}`);
  const [rx, ry, rw, rh] = view.sliceRect ?? [0, 0, 1, 1];
  const layer = (i: number, j: number): SetLayer => {
    const shifted: SurfaceView = { ...view, sliceRect: [rx - i * rw, ry - j * rh, rw, rh] };
    return {
      uniforms: (w, h, tile) => viewUniforms(shifted, w, h, tile),
      ...(tileable ? { weight: { x: fadeWeights(width, i), y: fadeWeights(height, j) } } : {}),
    };
  };
  return {
    // The border pixel lies one pixel past the image: a margin of 1 / min(width, height) in uv.
    mesh: sliceMesh(2 / Math.min(width, height)),
    layers: tileable
      ? [
          [0, 0],
          [1, 0],
          [0, 1],
          [1, 1],
        ].map(([i, j]) => layer(i, j))
      : [layer(0, 0)],
    texel: [rw / width, rh / height],
  };
}

/** The copy shifted `shift` (0 or 1) slices along an axis of n pixels: smoothstep over the axis's last half. */
function fadeWeights(n: number, shift: number): Float32Array {
  const w = new Float32Array(n);
  for (let i = 0; i < n; i++) {
    const s = Math.min(1, Math.max(0, ((i + 0.5) / n - 0.5) / 0.5));
    const f = s * s * (3 - 2 * s);
    w[i] = shift ? f : 1 - f;
  }
  return w;
}

/** Draws the layout over a width x height image and returns each attachment's image, rows top to bottom (see SetImages). */
function drawSet(
  device: FloatDevice,
  material: MaterialProgram,
  geometry: SetGeometry,
  layout: SetLayout,
  width: number,
  height: number,
  edge: number,
): (Uint8Array | Float32Array)[] {
  const border = geometry.texel ? 1 : 0;
  const max = device.info.maxRenderbufferSize - 2 * border;
  const tileW = Math.min(width, edge, max);
  const tileH = Math.min(height, edge, max);
  const [tw, th] = [tileW + 2 * border, tileH + 2 * border];
  const mesh = device.createMesh(geometry.mesh);
  const solid = geometry.background !== undefined;
  const target = device.createTarget(tw, th, layout.formats, solid);
  const images = layout.formats.map((f) =>
    f === 'rgba8' ? new Uint8Array(width * height * 4) : new Float32Array(width * height * 4),
  );
  const single = geometry.layers.length === 1 && !geometry.layers[0].weight;
  // The bordered tile of floats (the surface, or every attachment of a cross-fade) before it lands in the image.
  const tiles = layout.formats.map((f) => (f === 'rgba32f' ? new Float32Array(tw * th * 4) : null));
  try {
    for (let glY = 0; glY < height; glY += tileH) {
      for (let x = 0; x < width; x += tileW) {
        const cols = Math.min(tileW, width - x);
        const rows = Math.min(tileH, height - glY);
        for (const layer of geometry.layers) {
          device.draw({
            program: material.program,
            mesh,
            target,
            uniforms: {
              ...material.uniforms,
              ...layer.uniforms(width, height, [x - border, glY - border, cols + 2 * border, rows + 2 * border]),
            },
            viewport: [0, 0, cols + 2 * border, rows + 2 * border],
            clear: geometry.background,
            depthTest: solid,
          });
          layout.formats.forEach((format, a) => {
            const image = images[a];
            const surface = a === layout.surface && layout.texelNormals;
            if (single && !surface) {
              // Straight into the image, GL's rows bottom to top; flipped once at the end.
              read(device, target, [border, border, cols, rows], image.subarray((glY * width + x) * 4), width, a);
              return;
            }
            const tile = tiles[a]!;
            const rw = cols + 2 * border;
            read(device, target, [0, 0, rw, rows + 2 * border], tile, rw, a);
            if (surface) texelNormals(tile, rw, rows + 2 * border, geometry.texel!);
            land(tile, rw, border, image as Float32Array, width, height, x, glY, cols, rows, layer.weight, single);
          });
        }
      }
    }
  } finally {
    device.deleteTarget(target);
    device.deleteMesh(mesh);
  }
  layout.formats.forEach((_, a) => {
    if (single && !(a === layout.surface && layout.texelNormals)) flipRows(images[a], width, height);
  });
  return images;
}

function read(
  device: FloatDevice,
  target: TargetHandle,
  rect: readonly [number, number, number, number],
  dest: Uint8Array | Float32Array,
  rowLength: number,
  attachment: number,
): void {
  if (device.readPixelsInto) return device.readPixelsInto(target, rect, dest, rowLength, attachment);
  const got = device.readPixels(target, rect, attachment);
  const [, , w, h] = rect;
  for (let r = 0; r < h; r++) dest.set(got.subarray(r * w * 4, (r + 1) * w * 4), r * rowLength * 4);
}

/**
 * (height, slope x, slope y, strength) -> (height, unit normal) in place, for the tile's inner
 * pixels: the bump n = normalize(slope - strength * grad h, 1) of compiler/material.ts on a
 * flat surface, the gradient from the neighbours one pixel away on each side.
 */
function texelNormals(tile: Float32Array, w: number, h: number, texel: readonly [number, number]): void {
  const sx = 1 / (2 * texel[0]);
  const sy = 1 / (2 * texel[1]);
  const row = w * 4;
  // In place: a pixel reads its own slope and strength and only the heights (channel 0) of its neighbours.
  for (let y = 1; y < h - 1; y++) {
    for (let x = 1, i = (y * w + 1) * 4; x < w - 1; x++, i += 4) {
      const s = tile[i + 3];
      const nx = tile[i + 1] - s * (tile[i + 4] - tile[i - 4]) * sx;
      const ny = tile[i + 2] - s * (tile[i + row] - tile[i - row]) * sy;
      const l = 1 / Math.sqrt(nx * nx + ny * ny + 1);
      tile[i + 1] = nx * l;
      tile[i + 2] = ny * l;
      tile[i + 3] = l;
    }
  }
}

/** A bordered float tile's inner pixels into the image (rows top to bottom), weighted and summed, or copied when `single`. */
function land(
  tile: Float32Array,
  tw: number,
  border: number,
  image: Float32Array,
  width: number,
  height: number,
  x: number,
  glY: number,
  cols: number,
  rows: number,
  weight: SetLayer['weight'],
  single: boolean,
): void {
  for (let r = 0; r < rows; r++) {
    const gy = glY + r;
    const out = ((height - 1 - gy) * width + x) * 4;
    const from = ((r + border) * tw + border) * 4;
    if (single || !weight) {
      if (single) image.set(tile.subarray(from, from + cols * 4), out);
      else for (let i = 0; i < cols * 4; i++) image[out + i] += tile[from + i];
      continue;
    }
    const wy = weight.y[gy];
    for (let c = 0; c < cols; c++) {
      const w = weight.x[x + c] * wy;
      const s = from + c * 4;
      const d = out + c * 4;
      image[d] += w * tile[s];
      image[d + 1] += w * tile[s + 1];
      image[d + 2] += w * tile[s + 2];
      image[d + 3] += w * tile[s + 3];
    }
  }
}

/** Reverses the order of an RGBA image's rows in place. */
function flipRows(image: Uint8Array | Float32Array, width: number, height: number): void {
  const row = width * 4;
  const temp = image instanceof Uint8Array ? new Uint8Array(row) : new Float32Array(row);
  for (let top = 0, bottom = height - 1; top < bottom; top++, bottom--) {
    temp.set(image.subarray(top * row, (top + 1) * row));
    image.copyWithin(top * row, bottom * row, (bottom + 1) * row);
    image.set(temp, bottom * row);
  }
}
