/**
 * One draw for a whole texture set: every value the set's maps store, written by one
 * material program to up to four colour attachments (multiple render targets), so the
 * material is evaluated once per texel whatever the number of maps. 8-bit components go
 * four to an RGBA8 attachment (the target converts and rounds them, as a colour render
 * does); the height and the normal go to an RGBA32F attachment, (height, x, y, z), so
 * 16-bit heights and unit normals come back unrounded.
 *
 * Normals: `texelNormals` (the flat slice, normal +Z, neighbouring texels neighbouring
 * points) writes (height, p.x, p.y, strength), p the normal input's slope, and the renderer
 * turns it into (height, normal) with the height's central differences between neighbouring
 * texels (renderSet.ts): no extra height evaluations. Otherwise (a solid, a mesh's UV atlas)
 * the shader's exact 3D gradient gives the normal (compiler/material.ts).
 */
import type { MaterialChannel } from '../compiler/material';
import { MAX_ATTACHMENTS, type TargetFormat } from '../render/Device';
import {
  componentChannel,
  componentGlsl,
  encodeRegion,
  type Region,
  type Component,
  type MapId,
  type MapSpec,
  type Plane,
} from './maps';

export interface SetLayout {
  /** Attachment formats, in output location order. */
  readonly formats: readonly TargetFormat[];
  /** The material channels the program compiles. */
  readonly channels: readonly MaterialChannel[];
  /** A main() writing every attachment (location 0 is tg_fragColor). */
  readonly main: string;
  /** Where each stored component is: [attachment, channel]. */
  readonly slots: ReadonlyMap<Component, readonly [number, number]>;
  /** The attachment holding (height, normal x, y, z), or -1 when no map needs it. */
  readonly surface: number;
  /** Normals from the height's differences between neighbouring texels (the renderer does them). */
  readonly texelNormals: boolean;
  /** The maps, in the order given. */
  readonly maps: readonly MapSpec[];
}

export interface LayoutOptions {
  /** The geometry is the flat slice: normals from neighbouring texels (see the file comment). */
  readonly texelNormals: boolean;
  /** Every attachment RGBA32F (a tileable cross-fade sums floats, then rounds once). */
  readonly floatsOnly?: boolean;
}

/** The normal's components in the surface attachment, after the height. */
const SURFACE: readonly Component[] = ['height', 'normalX', 'normalY', 'normalZ'];

/** The layout of one draw that renders all of `maps`; throws a RangeError when they need more than four attachments. */
export function setLayout(maps: readonly MapSpec[], options: LayoutOptions): SetLayout {
  const normal = maps.some((m) => m.normal);
  const surfaceNeeded = normal || maps.some((m) => m.bitDepth === 16);
  for (const m of maps)
    if (m.bitDepth === 16 && !m.components.every((c) => c === 'height'))
      throw new RangeError(`the ${m.id} map has 16-bit components other than the height, which a set cannot render`);
  const bytes: Component[] = [];
  for (const m of maps) {
    if (m.normal || m.bitDepth === 16) continue;
    for (const c of m.components) if (!bytes.includes(c) && !(surfaceNeeded && c === 'height')) bytes.push(c);
  }
  const byteAttachments = Math.ceil(bytes.length / 4);
  const count = byteAttachments + (surfaceNeeded ? 1 : 0);
  if (count > MAX_ATTACHMENTS)
    throw new RangeError(`these maps need ${count} render targets, more than the ${MAX_ATTACHMENTS} a draw can write`);
  const formats: TargetFormat[] = [];
  const slots = new Map<Component, readonly [number, number]>();
  bytes.forEach((c, i) => slots.set(c, [Math.floor(i / 4), i % 4]));
  for (let a = 0; a < byteAttachments; a++) formats.push(options.floatsOnly ? 'rgba32f' : 'rgba8');
  const surface = surfaceNeeded ? formats.push('rgba32f') - 1 : -1;
  if (surfaceNeeded) SURFACE.forEach((c, k) => slots.set(c, [surface, k]));
  const texelNormals = options.texelNormals && normal;

  // Each attachment's four values as GLSL.
  const values = formats.map(() => ['0.0', '0.0', '0.0', '1.0']);
  for (const [c, [a, k]] of slots) values[a][k] = componentGlsl(c);
  if (surfaceNeeded) {
    const v = values[surface];
    v[0] = normal || maps.some((m) => m.components.includes('height')) ? componentGlsl('height') : '0.0';
    if (!normal) v.splice(1, 3, '0.0', '0.0', '1.0');
    else if (texelNormals)
      v.splice(
        1,
        3,
        'm.tangentNormal.x / m.tangentNormal.z',
        'm.tangentNormal.y / m.tangentNormal.z',
        'm.bumpStrength',
      );
  }
  const channels = new Set<MaterialChannel>();
  for (const c of slots.keys()) channels.add(componentChannel(c));
  if (bytes.includes('alpha')) channels.add('baseColor');
  if (!normal) channels.delete('normal');
  if (surfaceNeeded) channels.add('height');
  const outputs = formats.slice(1).map((_, i) => `layout(location = ${i + 1}) out vec4 tg_set${i + 1};\n`);
  const writes = values.map((v, i) => `    ${i === 0 ? 'tg_fragColor' : `tg_set${i}`} = vec4(${v.join(', ')});\n`);
  const main = `${outputs.join('')}void main() {\n    TgMaterial m = tg_material();\n${writes.join('')}}\n`;
  return { formats, channels: [...channels], main, slots, surface, texelNormals, maps };
}

/** What a set renderer reads back: one RGBA image per attachment, rows top to bottom; the surface attachment already holds (height, normal x, y, z). */
export type SetImages = readonly (Uint8Array | Float32Array)[];

/** Each map's samples (8 or 16 bits, its components per pixel) from the attachments' whole images. */
export function decodeSet(
  layout: SetLayout,
  images: SetImages,
  width: number,
  height: number,
): Map<MapId, Uint8Array | Uint16Array> {
  const samples = setSamples(layout, width, height);
  encodeSet(layout, images, samples, { cols: width, rows: height, from: 0, fromRow: width, to: 0, toRow: width });
  return samples;
}

/** Zeroed samples of every map of the layout, width x height. */
export function setSamples(layout: SetLayout, width: number, height: number): Map<MapId, Uint8Array | Uint16Array> {
  return new Map(
    layout.maps.map((m) => {
      const n = width * height * m.components.length;
      return [m.id, m.bitDepth === 16 ? new Uint16Array(n) : new Uint8Array(n)];
    }),
  );
}

/** A region of the attachments' images (a tile) encoded into every map's samples (see encodeRegion). */
export function encodeSet(
  layout: SetLayout,
  images: SetImages,
  samples: ReadonlyMap<MapId, Uint8Array | Uint16Array>,
  region: Region,
): void {
  for (const map of layout.maps) {
    const planes: Plane[] = map.components.map((c) => {
      // The DirectX normal's -Y is the normal's y, flipped by its encoding.
      const slot = layout.slots.get(c === 'normalYDown' ? 'normalY' : c);
      if (!slot) throw new Error(`the layout holds no ${c} for the ${map.id} map`);
      return { data: images[slot[0]], channel: slot[1] };
    });
    const out = samples.get(map.id);
    if (!out) throw new Error(`no samples for the ${map.id} map`);
    encodeRegion(map, planes, out, region);
  }
}
