/**
 * A texture set's files for a preset, on any renderer: the preset's maps rendered as floats
 * (by the caller: the Mesa device headless, WebGL2 in the browser), encoded here (packing,
 * bit depth, colour space, PNG), plus the MaterialX document, the preset's extras (the
 * Blender script) and optionally a GLB. `texgraph export` and the editor's export dialog
 * both build their sets with this, so their file names and bytes agree.
 */
import type { GraphDocument } from '../graph/types';
import { blenderScript } from './blenderScript';
import { materialGlb, type GlbMesh } from './glb';
import { encodeMap, HEIGHT_IN_NORMAL, mapSpec, type MapId, type MapSpec } from './maps';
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

/** How a set gets its pixels and PNGs. */
export interface SetRenderer {
  /** The raw RGBA floats of `map` (as mapMain writes them), size x size, rows top to bottom. */
  renderMap(map: MapSpec, size: number, tileable: boolean): Float32Array | Promise<Float32Array>;
  encodePng(image: MapImage): Uint8Array | Promise<Uint8Array>;
}

/** One file of a set. */
export interface SetFile {
  readonly file: string;
  readonly bytes: Uint8Array;
  readonly map?: MapId;
}

export const MAX_SET_SIZE = 8192;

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
  // Each map rendered once: the GLB reuses the preset's maps where they are the same, and the
  // height comes from a normal map's pass (HEIGHT_IN_NORMAL) when the set has one.
  const normalId = [...chosen.map((f) => f.map), ...(options.glb ? (['normalOpenGL'] as const) : [])].find(
    (id) => mapSpec(id).normal,
  );
  const renders = new Map<MapId, Promise<Float32Array>>();
  const render = (id: MapId) => {
    let hit = renders.get(id);
    if (!hit)
      renders.set(id, (hit = Promise.resolve(renderer.renderMap(mapSpec(id), size, options.tileable ?? false))));
    return hit;
  };
  const encoded = new Map<MapId, Promise<{ readonly samples: Uint8Array | Uint16Array; readonly png: Uint8Array }>>();
  const map = (id: MapId) => {
    let hit = encoded.get(id);
    if (!hit) {
      hit = (async () => {
        const spec = mapSpec(id);
        const fromNormal = id === 'height' && normalId !== undefined;
        const floats = await render(fromNormal ? normalId : id);
        const samples = encodeMap(spec, floats, size, size, fromNormal ? HEIGHT_IN_NORMAL : 0);
        const channels = spec.components.length as 1 | 3 | 4;
        const png = await renderer.encodePng({
          width: size,
          height: size,
          channels,
          samples,
          srgb: spec.colorSpace === 'srgb',
        });
        return { samples, png };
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
