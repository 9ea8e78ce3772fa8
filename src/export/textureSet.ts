/**
 * A texture set's files for a preset, on any renderer: the preset's maps rendered as samples
 * in one draw (by the caller, through renderSetMaps: the Mesa device headless, WebGL2 in the
 * browser), encoded here as PNGs (bit depth, colour space), plus the MaterialX document, the preset's extras (the
 * Blender script) and optionally a GLB. `texgraph export` and the editor's export dialog
 * both build their sets with this, so their file names and bytes agree.
 */
import type { GraphDocument } from '../graph/types';
import { blenderScript } from './blenderScript';
import { materialGlb, type GlbMesh } from './glb';
import { mapSpec, type MapId, type MapSpec } from './maps';
import type { MapImage } from './mapPng';
import { materialxDocument } from './materialx';
import { fileName, PRESETS, type PresetName } from './presets';

export interface TextureSetOptions {
  readonly preset: PresetName;
  /** Width and height of every map. */
  readonly size: number;
  /** The set's name in file names (already safe: see setName). */
  readonly name: string;
  /** Cross-fade the slice so every map repeats seamlessly. */
  readonly tileable?: boolean;
  /** Also write `{name}.glb`: the glTF material on a plane, its maps embedded. */
  readonly glb?: boolean;
  /** The GLB's mesh instead of the plane (a bake's, with the UVs its maps were baked into). */
  readonly glbMesh?: GlbMesh;
  /** Only these maps of the preset (all when absent); the GLB still gets the maps it needs. */
  readonly maps?: readonly MapId[];
}

/** Each map's samples: 8 or 16 bits, its components per pixel, rows top to bottom. */
export type MapSamples = ReadonlyMap<MapId, Uint8Array | Uint16Array>;

/** How a set gets its pixels and PNGs. */
export interface SetRenderer {
  /**
   * The samples of all of `maps`, size x size (encodeMap's form): renderSetMaps (renderSet.ts)
   * on a device and a geometry, the slice or a mesh's UV atlas, evaluates the material once.
   */
  renderMaps(maps: readonly MapSpec[], size: number, tileable: boolean): MapSamples | Promise<MapSamples>;
  encodePng(image: MapImage): Uint8Array | Promise<Uint8Array>;
}

/** One file of a set. */
export interface SetFile {
  readonly file: string;
  readonly bytes: Uint8Array;
  readonly map?: MapId;
}

export const MAX_SET_SIZE = 8192;

/** The maps a GLB embeds. */
const GLB_MAPS: readonly MapId[] = ['baseColor', 'orm', 'normalOpenGL', 'emission'];

/** The files of `options.preset` for `doc`, in the preset's order (then the MaterialX document, the Blender script and the GLB). */
export async function textureSet(
  doc: GraphDocument,
  options: TextureSetOptions,
  renderer: SetRenderer,
): Promise<SetFile[]> {
  const { size } = options;
  if (!Number.isInteger(size) || size < 1 || size > MAX_SET_SIZE)
    throw new RangeError(`the export size must be a whole number from 1 to ${MAX_SET_SIZE}, got ${size}`);
  const preset = PRESETS[options.preset];
  if (!preset)
    throw new RangeError(`no export preset "${options.preset}"; use one of ${Object.keys(PRESETS).join(', ')}`);
  const chosen = preset.files.filter((f) => !options.maps || options.maps.includes(f.map));
  // Every map in one render: the preset's, and those the GLB needs.
  const ids = new Set<MapId>(chosen.map((f) => f.map));
  if (options.glb) for (const id of GLB_MAPS) ids.add(id);
  const samples = await renderer.renderMaps(
    [...ids].map((id) => mapSpec(id)),
    size,
    options.tileable ?? false,
  );
  const encoded = new Map<MapId, Promise<{ readonly samples: Uint8Array | Uint16Array; readonly png: Uint8Array }>>();
  const map = (id: MapId) => {
    let hit = encoded.get(id);
    if (!hit) {
      hit = (async () => {
        const spec = mapSpec(id);
        const s = samples.get(id);
        if (!s) throw new Error(`the renderer returned no ${id} map`);
        const png = await renderer.encodePng({
          width: size,
          height: size,
          channels: spec.components.length as 1 | 3 | 4,
          samples: s,
          srgb: spec.colorSpace === 'srgb',
        });
        return { samples: s, png };
      })();
      encoded.set(id, hit);
    }
    return hit;
  };
  const files: SetFile[] = [];
  for (const f of chosen)
    files.push({ file: fileName(f.file, options.name), bytes: (await map(f.map)).png, map: f.map });
  const text = (s: string) => new TextEncoder().encode(s);
  files.push({ file: `${options.name}.mtlx`, bytes: text(materialxDocument(options.name, chosen)) });
  if (preset.blenderScript)
    files.push({
      file: `${options.name}_material.py`,
      bytes: text(blenderScript(options.name, chosen, bumpStrength(doc))),
    });
  if (options.glb) {
    const base = await map('baseColor');
    const emission = await map('emission');
    const glb = await materialGlb(
      {
        baseColor: base.png,
        orm: (await map('orm')).png,
        normal: (await map('normalOpenGL')).png,
        ...(emission.samples.some((v) => v > 0) ? { emission: emission.png } : {}),
      },
      {
        name: options.name,
        mesh: options.glbMesh,
        tileable: options.tileable,
        translucent: base.samples.some((v, i) => i % 4 === 3 && v < 255),
      },
    );
    files.push({ file: `${options.name}.glb`, bytes: glb });
  }
  return files;
}

/** The Output node's bump strength when it is a stored number (the relief a displacement should show), else the default. */
function bumpStrength(doc: GraphDocument): number {
  const out = doc.nodes.find((n) => n.type === 'output/surface');
  const v = out?.params.bump_strength;
  return typeof v === 'number' && Number.isFinite(v) ? v : 0.1;
}
