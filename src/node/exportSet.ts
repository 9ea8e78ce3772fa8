/**
 * Texture-set export through the Mesa device: the export module's set (src/export/textureSet.ts:
 * packing, file names, MaterialX, Blender script, GLB) with all maps rendered headless in one
 * draw per tile on the slice (src/export/renderSet.ts) and PNGs deflated by Node's zlib.
 */
import { heightReadsUv } from '../compiler/material';
import type { GraphDocument } from '../graph/types';
import {
  mapChannels,
  mapMain,
  mapSpec,
  renderSetMaps,
  sliceGeometry,
  type MapId,
  type MapSamples,
  type MapSpec,
  type PresetName,
} from '../export/index';
import { textureSet } from '../export/textureSet';
import type { SurfaceView } from '../render/surfaceView';
import { encodeMapPng } from './encodeMapPng';
import { materialProgram, renderFloats } from './renderMaterial';
import { sharedDevice } from './sharedDevice';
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
  /** The file's name (no folder). */
  readonly file: string;
  readonly bytes: Buffer;
  /** The map the file holds, for a map's PNG. */
  readonly map?: MapId;
}

const VIEW: SurfaceView = { shape: 'slice', time: 0 };

/** The raw floats of one map alone (RGBA per pixel, as mapMain writes them, rows top to bottom), for inspecting a map. */
export function renderMap(doc: GraphDocument, map: MapId, size: number, tileable = false): Float32Array {
  const spec = mapSpec(map);
  return renderFloats(materialProgram(doc, VIEW, mapChannels(spec), mapMain(spec)), VIEW, size, size, { tileable });
}

/** The samples of `maps` for `doc` (encodeMap's form), from one draw per tile on the slice. */
export function renderMaps(
  doc: GraphDocument,
  maps: readonly MapSpec[],
  size: number,
  tileable = false,
): Promise<MapSamples> {
  return renderSetMaps(
    sharedDevice(),
    (channels, main, bumpByCaller) => materialProgram(doc, VIEW, channels, main, bumpByCaller),
    sliceGeometry(VIEW, size, size, tileable, !heightReadsUv(doc)),
    maps,
    size,
    { keepTarget: true },
  );
}

/** The files of `options.preset` for `doc`, in the preset's order (then the MaterialX document, the Blender script and the GLB). */
export async function exportSet(doc: GraphDocument, options: ExportOptions): Promise<ExportedFile[]> {
  let files;
  try {
    files = await textureSet(doc, options, {
      renderMaps: (maps, size, tileable) => renderMaps(doc, maps, size, tileable),
      encodePng: (image) => encodeMapPng(image, options.level),
    });
  } catch (e) {
    throw e instanceof RangeError ? new TexgraphError(e.message) : e;
  }
  return files.map((f) => ({ ...f, bytes: Buffer.from(f.bytes.buffer, f.bytes.byteOffset, f.bytes.length) }));
}
