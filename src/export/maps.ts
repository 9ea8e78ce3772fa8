/**
 * The maps a texture set can hold: which material values go into which PNG channel, how
 * each value is encoded, the bit depth and the colour space. Packing is data, so each
 * preset (presets.ts) picks maps and names them, and an app or a script can add its own.
 */
import type { MaterialChannel } from '../compiler/material';

/** One value a map channel stores. Normal components are tangent-space, in [-1, 1]. */
export type Component =
  | 'baseR'
  | 'baseG'
  | 'baseB'
  | 'alpha'
  | 'roughness'
  | 'smoothness'
  | 'metallic'
  | 'occlusion'
  | 'height'
  | 'opacity'
  | 'normalX'
  | 'normalY'
  | 'normalYDown'
  | 'normalZ'
  | 'emissionR'
  | 'emissionG'
  | 'emissionB';

/** How a map's bytes are meant to be read: sRGB-encoded colour, or linear data. */
export type ColorSpace = 'srgb' | 'linear';

export interface MapSpec {
  /** Key of the map in a preset ("baseColor", "orm", ...). */
  readonly id: MapId;
  /** One (grey), three (RGB) or four (RGBA) components, in channel order. */
  readonly components: readonly Component[];
  readonly bitDepth: 8 | 16;
  readonly colorSpace: ColorSpace;
  /** A tangent-space normal: renormalised after a tileable cross-fade. */
  readonly normal?: boolean;
}

/** Every map texgraph writes. */
export const MAPS = {
  // Base colour: texgraph's colours are already sRGB-encoded, so they are stored unchanged.
  baseColor: { components: ['baseR', 'baseG', 'baseB', 'alpha'], bitDepth: 8, colorSpace: 'srgb' },
  baseColorRgb: { components: ['baseR', 'baseG', 'baseB'], bitDepth: 8, colorSpace: 'srgb' },
  orm: { components: ['occlusion', 'roughness', 'metallic'], bitDepth: 8, colorSpace: 'linear' },
  // Unity's metallic map: metallic in RGB, smoothness (1 - roughness) in alpha.
  metallicSmoothness: {
    components: ['metallic', 'metallic', 'metallic', 'smoothness'],
    bitDepth: 8,
    colorSpace: 'linear',
  },
  normalOpenGL: { components: ['normalX', 'normalY', 'normalZ'], bitDepth: 8, colorSpace: 'linear', normal: true },
  normalDirectX: { components: ['normalX', 'normalYDown', 'normalZ'], bitDepth: 8, colorSpace: 'linear', normal: true },
  height: { components: ['height'], bitDepth: 16, colorSpace: 'linear' },
  roughness: { components: ['roughness'], bitDepth: 8, colorSpace: 'linear' },
  metallic: { components: ['metallic'], bitDepth: 8, colorSpace: 'linear' },
  occlusion: { components: ['occlusion'], bitDepth: 8, colorSpace: 'linear' },
  opacity: { components: ['opacity'], bitDepth: 8, colorSpace: 'linear' },
  emission: { components: ['emissionR', 'emissionG', 'emissionB'], bitDepth: 8, colorSpace: 'srgb' },
} as const satisfies Record<string, Omit<MapSpec, 'id'>>;

export type MapId = keyof typeof MAPS;

/** The map spec of `id`. */
export function mapSpec(id: MapId): MapSpec {
  return { id, ...MAPS[id] };
}

/** Each component as GLSL over `m` (a TgMaterial), and the material channel it needs. */
const COMPONENTS: Readonly<
  Record<
    Component,
    { readonly glsl: string; readonly channel: MaterialChannel; readonly signed?: boolean; readonly flip?: boolean }
  >
> = {
  baseR: { glsl: 'm.baseColor.r', channel: 'baseColor' },
  baseG: { glsl: 'm.baseColor.g', channel: 'baseColor' },
  baseB: { glsl: 'm.baseColor.b', channel: 'baseColor' },
  alpha: { glsl: 'm.baseColor.a * m.opacity', channel: 'opacity' },
  roughness: { glsl: 'm.roughness', channel: 'roughness' },
  smoothness: { glsl: '1.0 - m.roughness', channel: 'roughness' },
  metallic: { glsl: 'm.metallic', channel: 'metallic' },
  occlusion: { glsl: 'm.occlusion', channel: 'occlusion' },
  height: { glsl: 'm.height', channel: 'height' },
  opacity: { glsl: 'm.opacity', channel: 'opacity' },
  normalX: { glsl: 'm.tangentNormal.x', channel: 'normal', signed: true },
  normalY: { glsl: 'm.tangentNormal.y', channel: 'normal', signed: true },
  // DirectX convention: green is -Y (the tangent frame's v axis pointing down the image).
  normalYDown: { glsl: 'm.tangentNormal.y', channel: 'normal', signed: true, flip: true },
  normalZ: { glsl: 'm.tangentNormal.z', channel: 'normal', signed: true },
  emissionR: { glsl: 'm.emission.r', channel: 'emission' },
  emissionG: { glsl: 'm.emission.g', channel: 'emission' },
  emissionB: { glsl: 'm.emission.b', channel: 'emission' },
};

/** The material channels a map needs compiled (alpha needs the base colour too). */
export function mapChannels(map: MapSpec): MaterialChannel[] {
  const set = new Set<MaterialChannel>(map.components.map((c) => COMPONENTS[c].channel));
  if (map.components.includes('alpha')) set.add('baseColor');
  if (map.normal) set.add('height'); // carried in w: see mapMain
  return [...set];
}

/**
 * A main() writing the map's raw component values (normals in [-1, 1]) to tg_fragColor,
 * for a float target; encodeMap turns them into the file's samples. A normal map's pass
 * also writes the height in w (HEIGHT_IN_NORMAL): the bump evaluates the height around
 * the point anyway, so a set takes its height map from that pass instead of one of its own.
 */
export function mapMain(map: MapSpec): string {
  const values = [0, 1, 2, 3].map((i) =>
    i < map.components.length
      ? COMPONENTS[map.components[i]].glsl
      : map.normal && i === HEIGHT_IN_NORMAL
        ? 'm.height'
        : '1.0',
  );
  return `void main() {\n    TgMaterial m = tg_material();\n    tg_fragColor = vec4(${values.join(', ')});\n}\n`;
}

/** The channel of a normal map's float render that holds the height. */
export const HEIGHT_IN_NORMAL = 3;

/** The GLSL of component `c` over `m` (a TgMaterial): normal components raw, in [-1, 1]. */
export function componentGlsl(c: Component): string {
  return COMPONENTS[c].glsl;
}

/** The material channel component `c` needs compiled. */
export function componentChannel(c: Component): MaterialChannel {
  return COMPONENTS[c].channel;
}

/**
 * Where one component of a map is read: RGBA pixels (rows top to bottom), the value at
 * `channel`. Floats are raw values (encodeMap scales them); bytes are the sample already
 * (an RGBA8 render target converted it), copied as they are.
 */
export interface Plane {
  readonly data: Float32Array | Uint8Array;
  readonly channel: number;
}

/**
 * Raw RGBA floats of a map (as mapMain writes them, rows top to bottom) -> its samples: 8 or
 * 16 bits, components per pixel. `channel` is the float channel of the first component (the
 * height read from a normal map's pass is at HEIGHT_IN_NORMAL).
 */
export function encodeMap(
  map: MapSpec,
  floats: Float32Array,
  width: number,
  height: number,
  channel = 0,
): Uint8Array | Uint16Array {
  return encodeMapFrom(
    map,
    map.components.map((_, k) => ({ data: floats, channel: channel + k })),
    width,
    height,
  );
}

/**
 * A map's samples from one plane per component (encodeMap's scaling for floats, bytes as
 * they are). A normal map reads x, y, z from three consecutive float channels, the first
 * given, and stores each pixel's unit vector (a tileable cross-fade averages unit vectors).
 */
export function encodeMapFrom(
  map: MapSpec,
  planes: readonly Plane[],
  width: number,
  height: number,
): Uint8Array | Uint16Array {
  const n = map.components.length;
  const out = map.bitDepth === 16 ? new Uint16Array(width * height * n) : new Uint8Array(width * height * n);
  encodeRegion(map, planes, out, { cols: width, rows: height, from: 0, fromRow: width, to: 0, toRow: width });
  return out;
}

/**
 * A rectangle of `cols` x `rows` pixels: read from pixel `from` of the planes, `fromRow`
 * pixels a row; written to pixel `to` of the samples, `toRow` pixels a row (negative: rows
 * reversed, as GL's bottom-up rows land in an image's top-down ones).
 */
export interface Region {
  readonly cols: number;
  readonly rows: number;
  readonly from: number;
  readonly fromRow: number;
  readonly to: number;
  readonly toRow: number;
}

/** encodeMapFrom over a region of the planes into a region of `out` (a tile into the whole map). */
export function encodeRegion(
  map: MapSpec,
  planes: readonly Plane[],
  out: Uint8Array | Uint16Array,
  region: Region,
): void {
  const n = map.components.length;
  const max = map.bitDepth === 16 ? 65535 : 255;
  const { cols, rows } = region;
  const scale = (c: Component) => {
    const spec = COMPONENTS[c];
    return [(spec.signed ? (spec.flip ? -0.5 : 0.5) : 1) * max, (spec.signed ? 0.5 : 0) * max];
  };
  const src = (r: number) => (region.from + r * region.fromRow) * 4;
  const dst = (r: number) => (region.to + r * region.toRow) * n;
  if (map.normal) {
    const { data, channel } = planes[0];
    if (!(data instanceof Float32Array)) throw new TypeError(`the ${map.id} map needs its normals as floats`);
    const ab = map.components.map(scale).flat();
    for (let r = 0; r < rows; r++)
      if (out instanceof Uint8Array && n === 3) unitNormals8(data, src(r) + channel, out, dst(r), cols, ab);
      else unitNormals(data, src(r) + channel, out, dst(r), n, cols, ab, max);
    return;
  }
  // Every component from one RGBA8 image: four in order are rows of the image itself, else one gather.
  const whole = planes[0].data;
  if (whole instanceof Uint8Array && out instanceof Uint8Array && planes.every((p) => p.data === whole)) {
    const c = planes.map((p) => p.channel);
    const inOrder = n === 4 && c.every((ch, k) => ch === k);
    for (let r = 0; r < rows; r++) {
      if (inOrder) out.set(whole.subarray(src(r), src(r) + cols * 4), dst(r));
      else if (n === 3) gathered3(whole, src(r), out, dst(r), c[0], c[1], c[2], cols);
      else for (let k = 0; k < n; k++) copied8(whole, out, src(r) + c[k], dst(r) + k, n, cols);
    }
    return;
  }
  for (let k = 0; k < n; k++) {
    const { data, channel } = planes[k];
    // v -> v * a + b in [0, max], clamped (NaN and infinities to 0) and rounded.
    const [a, b] = scale(map.components[k]);
    for (let r = 0; r < rows; r++) {
      const i = src(r) + channel;
      const o = dst(r) + k;
      if (data instanceof Uint8Array) {
        if (!(out instanceof Uint8Array)) throw new TypeError(`the ${map.id} map's 16-bit samples need floats`);
        copied8(data, out, i, o, n, cols);
      } else if (out instanceof Uint8Array) scaled8(data, out, i, o, n, cols, a, b);
      else scaled16(data, out, i, o, n, cols, a, b);
    }
  }
}

// The loops of encodeMapFrom, one per input and output type so each stays monomorphic (a
// map is 4M samples a component at 2048²). Math.round(v) = (v + 0.5) | 0 for 0 < v < max.
function copied8(f: Uint8Array, out: Uint8Array, i: number, o: number, n: number, pixels: number) {
  for (let p = 0; p < pixels; p++, i += 4, o += n) out[o] = f[i];
}

function gathered3(
  f: Uint8Array,
  i: number,
  out: Uint8Array,
  o: number,
  c0: number,
  c1: number,
  c2: number,
  pixels: number,
) {
  for (let p = 0; p < pixels; p++, i += 4, o += 3) {
    out[o] = f[i + c0];
    out[o + 1] = f[i + c1];
    out[o + 2] = f[i + c2];
  }
}

function scaled8(
  f: Float32Array,
  out: Uint8Array,
  i: number,
  o: number,
  n: number,
  pixels: number,
  a: number,
  b: number,
) {
  for (let p = 0; p < pixels; p++, i += 4, o += n) {
    const v = f[i] * a + b;
    out[o] = v - v === 0 && v > 0 ? (v < 255 ? (v + 0.5) | 0 : 255) : 0;
  }
}

function scaled16(
  f: Float32Array,
  out: Uint16Array,
  i: number,
  o: number,
  n: number,
  pixels: number,
  a: number,
  b: number,
) {
  for (let p = 0; p < pixels; p++, i += 4, o += n) {
    const v = f[i] * a + b;
    out[o] = v - v === 0 && v > 0 ? (v < 65535 ? (v + 0.5) | 0 : 65535) : 0;
  }
}

/** unitNormals for the usual 8-bit RGB normal map, the clamp written out (a closure over `max` is several times slower). */
function unitNormals8(f: Float32Array, q: number, out: Uint8Array, o: number, pixels: number, ab: readonly number[]) {
  const [a0, b0, a1, b1, a2, b2] = ab;
  for (let p = 0; p < pixels; p++, q += 4, o += 3) {
    const x = f[q],
      y = f[q + 1],
      z = f[q + 2];
    const l = Math.sqrt(x * x + y * y + z * z);
    const s = l > 0 ? 1 / l : 1;
    const u = x * s * a0 + b0;
    const v = y * s * a1 + b1;
    const w = z * s * a2 + b2;
    out[o] = u - u === 0 && u > 0 ? (u < 255 ? (u + 0.5) | 0 : 255) : 0;
    out[o + 1] = v - v === 0 && v > 0 ? (v < 255 ? (v + 0.5) | 0 : 255) : 0;
    out[o + 2] = w - w === 0 && w > 0 ? (w < 255 ? (w + 0.5) | 0 : 255) : 0;
  }
}

/** A normal map's samples: x, y, z of each pixel's unit vector (from float q on), scaled by ab = [a0, b0, a1, b1, a2, b2]. */
function unitNormals(
  f: Float32Array,
  q: number,
  out: Uint8Array | Uint16Array,
  o: number,
  n: number,
  pixels: number,
  ab: readonly number[],
  max: number,
) {
  const [a0, b0, a1, b1, a2, b2] = ab;
  const clamp = (v: number) => (v - v === 0 && v > 0 ? (v < max ? (v + 0.5) | 0 : max) : 0);
  for (let p = 0; p < pixels; p++, q += 4, o += n) {
    const x = f[q],
      y = f[q + 1],
      z = f[q + 2];
    const l = Math.sqrt(x * x + y * y + z * z);
    const s = l > 0 ? 1 / l : 1;
    out[o] = clamp(x * s * a0 + b0);
    out[o + 1] = clamp(y * s * a1 + b1);
    out[o + 2] = clamp(z * s * a2 + b2);
  }
}
