/**
 * A texture set's maps from one draw per tile (setLayout.ts), on any Device and any
 * geometry: the geometry says what is drawn (the slice today; a mesh's UV atlas for a bake)
 * and whether its normals come from neighbouring texels. The draw is tiled, each attachment
 * read back (bytes straight into the image), and the maps' samples decoded from them.
 */
import type { MaterialChannel } from '../compiler/material';
import type { MeshData, TargetFormat, TargetHandle, UniformInput } from '../render/Device';
import { sliceMesh } from '../render/shapes/sliceMesh';
import { viewUniforms, type PixelRect, type SurfaceView } from '../render/surfaceView';
import type { MapId, MapSpec } from './maps';
import type { FloatDevice, MaterialProgram } from './renderFloats';
import { encodeSet, setLayout, setSamples, type SetLayout } from './setLayout';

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
  /** Keep the tile target for the device's next set (a process exporting many: the CLI, tests); freed otherwise. */
  readonly keepTarget?: boolean;
}

/** The tile target kept per device (keepTarget): reused while sizes and formats stay the same. */
const kept = new WeakMap<FloatDevice, { readonly key: string; readonly target: TargetHandle }>();

function tileTarget(
  device: FloatDevice,
  width: number,
  height: number,
  formats: readonly TargetFormat[],
  depth: boolean,
  keep: boolean,
): TargetHandle {
  const key = `${width}x${height}:${formats.join(',')}:${depth}`;
  const old = kept.get(device);
  if (old?.key === key) return old.target;
  if (old) device.deleteTarget(old.target);
  kept.delete(device);
  const target = device.createTarget(width, height, formats, depth);
  if (keep) kept.set(device, { key, target });
  return target;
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
  const samples = setSamples(layout, size, size);
  drawSet(device, material, geometry, layout, size, size, options.tile ?? 1024, samples, options.keepTarget ?? false);
  return samples;
}

/**
 * The 2D slice of `view` as a set's geometry, `tileable`: cross-faded with copies shifted by
 * one slice; `texelNormals` false keeps the shader's exact bump (a height that reads uv, see
 * heightReadsUv, bumps nothing there and must not here either).
 */
export function sliceGeometry(
  view: SurfaceView,
  width: number,
  height: number,
  tileable: boolean,
  texelNormals = true,
): SetGeometry {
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
    // The border pixel lies one pixel past the image: a margin over 1 / min(width, height) in uv.
    mesh: sliceMesh(texelNormals ? 2 / Math.min(width, height) : 0),
    layers: tileable
      ? [
          [0, 0],
          [1, 0],
          [0, 1],
          [1, 1],
        ].map(([i, j]) => layer(i, j))
      : [layer(0, 0)],
    ...(texelNormals ? { texel: [rw / width, rh / height] as const } : {}),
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

/**
 * Draws the layout over a width x height image into `samples`. One layer: each tile encoded
 * into the maps as soon as it is read (floats never held whole). Several: every attachment
 * summed as floats over the whole image, weighted, then encoded once.
 */
function drawSet(
  device: FloatDevice,
  material: MaterialProgram,
  geometry: SetGeometry,
  layout: SetLayout,
  width: number,
  height: number,
  edge: number,
  samples: ReadonlyMap<MapId, Uint8Array | Uint16Array>,
  keep: boolean,
): void {
  const border = geometry.texel ? 1 : 0;
  const max = device.info.maxRenderbufferSize - 2 * border;
  const tileW = Math.min(width, edge, max);
  const tileH = Math.min(height, edge, max);
  const [tw, th] = [tileW + 2 * border, tileH + 2 * border];
  const mesh = device.createMesh(geometry.mesh);
  const solid = geometry.background !== undefined;
  const target = tileTarget(device, tw, th, layout.formats, solid, keep);
  const single = geometry.layers.length === 1 && !geometry.layers[0].weight;
  // Each attachment's bordered tile as read back.
  const tiles = layout.formats.map((f) =>
    f === 'rgba8' ? new Uint8Array(tw * th * 4) : new Float32Array(tw * th * 4),
  );
  const sums = single ? [] : layout.formats.map(() => new Float32Array(width * height * 4));
  try {
    for (let glY = 0; glY < height; glY += tileH) {
      for (let x = 0; x < width; x += tileW) {
        const cols = Math.min(tileW, width - x);
        const rows = Math.min(tileH, height - glY);
        const [rw, rh] = [cols + 2 * border, rows + 2 * border];
        for (const layer of geometry.layers) {
          device.draw({
            program: material.program,
            mesh,
            target,
            uniforms: { ...material.uniforms, ...layer.uniforms(width, height, [x - border, glY - border, rw, rh]) },
            viewport: [0, 0, rw, rh],
            clear: geometry.background,
            depthTest: solid,
          });
          layout.formats.forEach((_, a) => {
            const tile = tiles[a];
            read(device, target, [0, 0, rw, rh], tile, rw, a);
            if (a === layout.surface && layout.texelNormals)
              texelNormals(tile as Float32Array, rw, rh, geometry.texel!, !single);
            if (!single)
              add(tile as Float32Array, rw, border, sums[a], width, height, x, glY, cols, rows, layer.weight);
          });
          if (single)
            // The tile inside its border; GL's rows bottom up into the maps' rows top down.
            encodeSet(layout, tiles, samples, {
              cols,
              rows,
              from: border * rw + border,
              fromRow: rw,
              to: (height - 1 - glY) * width + x,
              toRow: -width,
            });
        }
      }
    }
  } finally {
    if (!keep) device.deleteTarget(target);
    device.deleteMesh(mesh);
  }
  if (!single)
    encodeSet(layout, sums, samples, { cols: width, rows: height, from: 0, fromRow: width, to: 0, toRow: width });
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
 * (height, slope x, slope y, strength) -> (height, normal) in place, for the tile's inner
 * pixels: the bump n = normalize(slope - strength * grad h, 1) of compiler/material.ts on a
 * flat surface, the gradient from the neighbours one pixel away on each side. `unit`: normalised
 * here (a cross-fade averages unit vectors); else left to the encoding, which normalises anyway.
 */
function texelNormals(tile: Float32Array, w: number, h: number, texel: readonly [number, number], unit: boolean): void {
  const sx = 1 / (2 * texel[0]);
  const sy = 1 / (2 * texel[1]);
  const row = w * 4;
  // In place: a pixel reads its own slope and strength and only the heights (channel 0) of its neighbours.
  for (let y = 1; y < h - 1; y++) {
    for (let x = 1, i = (y * w + 1) * 4; x < w - 1; x++, i += 4) {
      const s = tile[i + 3];
      const nx = tile[i + 1] - s * (tile[i + 4] - tile[i - 4]) * sx;
      const ny = tile[i + 2] - s * (tile[i + row] - tile[i - row]) * sy;
      const l = unit ? 1 / Math.sqrt(nx * nx + ny * ny + 1) : 1;
      tile[i + 1] = nx * l;
      tile[i + 2] = ny * l;
      tile[i + 3] = l;
    }
  }
}

/** A float tile's inner pixels (inside `border`), weighted, added to the image (rows top to bottom). */
function add(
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
): void {
  for (let r = 0; r < rows; r++) {
    const gy = glY + r;
    const out = ((height - 1 - gy) * width + x) * 4;
    const from = ((r + border) * tw + border) * 4;
    const wy = weight ? weight.y[gy] : 1;
    for (let c = 0; c < cols; c++) {
      const w = weight ? weight.x[x + c] * wy : 1;
      const s = from + c * 4;
      const d = out + c * 4;
      image[d] += w * tile[s];
      image[d + 1] += w * tile[s + 1];
      image[d + 2] += w * tile[s + 2];
      image[d + 3] += w * tile[s + 3];
    }
  }
}
