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
  return [...set];
}

/**
 * A main() writing the map's raw component values (normals in [-1, 1]) to tg_fragColor,
 * for a float target; encodeMap turns them into the file's samples.
 */
export function mapMain(map: MapSpec): string {
  const values = [0, 1, 2, 3].map((i) => (i < map.components.length ? COMPONENTS[map.components[i]].glsl : '1.0'));
  return `void main() {\n    TgMaterial m = tg_material();\n    tg_fragColor = vec4(${values.join(', ')});\n}\n`;
}

/** Raw RGBA floats of a map (as mapMain writes them, rows top to bottom) -> its samples: 8 or 16 bits, components per pixel. */
export function encodeMap(map: MapSpec, floats: Float32Array, width: number, height: number): Uint8Array | Uint16Array {
  const n = map.components.length;
  const max = map.bitDepth === 16 ? 65535 : 255;
  const out = map.bitDepth === 16 ? new Uint16Array(width * height * n) : new Uint8Array(width * height * n);
  const specs = map.components.map((c) => COMPONENTS[c]);
  for (let p = 0; p < width * height; p++) {
    let scale = 1;
    if (map.normal) {
      // A tileable cross-fade averages unit vectors; the map stores unit normals.
      const l = Math.hypot(floats[p * 4], floats[p * 4 + 1], floats[p * 4 + 2]);
      scale = l > 0 ? 1 / l : 1;
    }
    for (let k = 0; k < n; k++) {
      const spec = specs[k];
      let v = floats[p * 4 + k];
      if (spec.signed) v = (spec.flip ? -v : v) * scale * 0.5 + 0.5;
      out[p * n + k] = Math.round(Math.min(1, Math.max(0, Number.isFinite(v) ? v : 0)) * max);
    }
  }
  return out;
}
