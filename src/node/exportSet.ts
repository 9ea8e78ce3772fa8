/**
 * Texture-set export through the Mesa device: each map of a preset rendered on the 2D slice
 * as floats (its material channels only), encoded by the pure export module (packing, bit
 * depth, colour space) and written as PNG; plus a MaterialX document, the preset's extras
 * (the Blender script) and optionally a GLB.
 */
import type { GraphDocument } from '../graph/types';
import {
  blenderScript,
  encodeMap,
  fileName,
  mapChannels,
  mapMain,
  mapSpec,
  materialGlb,
  materialxDocument,
  PRESETS,
  type MapId,
  type PresetName,
} from '../export/index';
import type { SurfaceView } from '../render/surfaceView';
import { encodeMapPng } from './encodeMapPng';
import { materialProgram, renderFloats } from './renderMaterial';
import { TexgraphError } from './TexgraphError';

export interface ExportOptions {
  readonly preset: PresetName;
  /** Width and height of every map. */
  readonly size: number;
  /** The set's name in file names (already safe: see setName). */
  readonly name: string;
  /** Cross-fade the slice so every map repeats seamlessly. */
  readonly tileable?: boolean;
  /** PNG compression level 0-9. */
  readonly level?: number;
  /** Also write `{name}.glb`: the glTF material on a plane, its maps embedded. */
  readonly glb?: boolean;
}

/** One file of a set. */
export interface ExportedFile {
  readonly file: string;
  readonly bytes: Buffer;
  readonly map?: MapId;
}

const VIEW: SurfaceView = { shape: 'plane', time: 0 };
const MAX_SIZE = 8192;

/** The raw floats of one map (RGBA per pixel, rows top to bottom). */
export function renderMap(doc: GraphDocument, map: MapId, size: number, tileable = false): Float32Array {
  const spec = mapSpec(map);
  return renderFloats(materialProgram(doc, VIEW, mapChannels(spec), mapMain(spec)), VIEW, size, size, { tileable });
}

/** The files of `options.preset` for `doc`, in the preset's order (then the MaterialX document, the Blender script and the GLB). */
export async function exportSet(doc: GraphDocument, options: ExportOptions): Promise<ExportedFile[]> {
  const { size } = options;
  if (!Number.isInteger(size) || size < 1 || size > MAX_SIZE)
    throw new TexgraphError(`the export size must be a whole number from 1 to ${MAX_SIZE}, got ${size}`);
  const preset = PRESETS[options.preset];
  // Each map rendered once: the GLB reuses the preset's maps where they are the same.
  const encoded = new Map<MapId, { readonly samples: Uint8Array | Uint16Array; readonly png: Buffer }>();
  const map = (id: MapId) => {
    let hit = encoded.get(id);
    if (!hit) {
      const spec = mapSpec(id);
      const samples = encodeMap(spec, renderMap(doc, id, size, options.tileable), size, size);
      const png = encodeMapPng(
        {
          width: size,
          height: size,
          channels: spec.components.length as 1 | 3 | 4,
          samples,
          srgb: spec.colorSpace === 'srgb',
        },
        options.level,
      );
      encoded.set(id, (hit = { samples, png }));
    }
    return hit;
  };
  const files: ExportedFile[] = preset.files.map((f) => ({
    file: fileName(f.file, options.name),
    bytes: map(f.map).png,
    map: f.map,
  }));
  files.push({ file: `${options.name}.mtlx`, bytes: Buffer.from(materialxDocument(options.name, preset.files)) });
  if (preset.blenderScript)
    files.push({
      file: `${options.name}_material.py`,
      bytes: Buffer.from(blenderScript(options.name, preset.files, bumpStrength(doc))),
    });
  if (options.glb) {
    const base = map('baseColor');
    const emission = map('emission');
    const glb = await materialGlb(
      {
        baseColor: base.png,
        orm: map('orm').png,
        normal: map('normalOpenGL').png,
        ...(emission.samples.some((v) => v > 0) ? { emission: emission.png } : {}),
      },
      {
        name: options.name,
        tileable: options.tileable,
        translucent: base.samples.some((v, i) => i % 4 === 3 && v < 255),
      },
    );
    files.push({ file: `${options.name}.glb`, bytes: Buffer.from(glb) });
  }
  return files;
}

/** The Output node's bump strength when it is a stored number (the relief a displacement should show), else the default. */
function bumpStrength(doc: GraphDocument): number {
  const out = doc.nodes.find((n) => n.type === 'output/surface');
  const v = out?.params.bump_strength;
  return typeof v === 'number' && Number.isFinite(v) ? v : 0.1;
}
