/**
 * A three.js MeshStandardMaterial from a texture set written by texgraph (`texgraph export`
 * or the editor's export dialog). The file names come from the presets of src/export, so
 * this helper, the command and the dialog agree on them. Colour spaces follow what each
 * file holds: base colour and emission sRGB, ORM, normal and the grey maps linear data.
 * three reads roughness from G, metallic from B and occlusion from R, as glTF does, so
 * the ORM file serves all three, and a grey map (R = G = B) serves any one of them.
 */
import { MeshStandardMaterial, NoColorSpace, RepeatWrapping, SRGBColorSpace, TextureLoader, type Texture } from 'three';
import type { MapId } from '../export/maps';
import { fileName, PRESETS, type PresetName } from '../export/presets';

/** The material slot a map of a set fills. */
export type TextureSetSlot =
  'baseColor' | 'orm' | 'roughness' | 'metallic' | 'occlusion' | 'normal' | 'opacity' | 'emission';

const SLOTS: Partial<Record<MapId, TextureSetSlot>> = {
  baseColor: 'baseColor',
  baseColorRgb: 'baseColor',
  orm: 'orm',
  roughness: 'roughness',
  metallic: 'metallic',
  occlusion: 'occlusion',
  normalOpenGL: 'normal',
  normalDirectX: 'normal',
  opacity: 'opacity',
  emission: 'emission',
};

/** The textures of a set by slot; any may be missing (the material keeps glTF's default). */
export type TextureSetTextures = Partial<Record<TextureSetSlot, Texture>>;

/** How a set was exported. */
export interface TextureSetOptions {
  /** The normal map is DirectX (-Y, green down): read with normalScale.y = -1. */
  readonly directX?: boolean;
  /** Repeat wrapping on every map (a set exported with --tileable). */
  readonly tileable?: boolean;
}

/** The files of `preset` for the set `name` that a MeshStandardMaterial uses, and whether its normal is DirectX. */
export function textureSetFiles(
  preset: PresetName,
  name: string,
): { readonly files: Readonly<Partial<Record<TextureSetSlot, string>>>; readonly directX: boolean } {
  const spec = PRESETS[preset];
  if (!spec) throw new Error(`texgraph/three: no preset "${preset}"; use one of ${Object.keys(PRESETS).join(', ')}`);
  if (preset === 'unity-urp')
    throw new Error(
      'texgraph/three: the unity-urp set stores smoothness, which three.js cannot read; export gltf instead',
    );
  const files: Partial<Record<TextureSetSlot, string>> = {};
  for (const f of spec.files) {
    const slot = SLOTS[f.map];
    if (slot) files[slot] = fileName(f.file, name);
  }
  return { files, directX: spec.files.some((f) => f.map === 'normalDirectX') };
}

/** The material from a set's textures (loaded with three's TextureLoader: flipY, so the image's top row is at v = 1). */
export function textureSetMaterial(
  textures: TextureSetTextures,
  options: TextureSetOptions = {},
): MeshStandardMaterial {
  for (const [slot, t] of Object.entries(textures)) {
    if (!t) continue;
    t.colorSpace = slot === 'baseColor' || slot === 'emission' ? SRGBColorSpace : NoColorSpace;
    if (options.tileable) t.wrapS = t.wrapT = RepeatWrapping;
    t.needsUpdate = true;
  }
  const { orm } = textures;
  const material = new MeshStandardMaterial({
    map: textures.baseColor ?? null,
    roughnessMap: textures.roughness ?? orm ?? null,
    metalnessMap: textures.metallic ?? orm ?? null,
    aoMap: textures.occlusion ?? orm ?? null,
    // The maps hold the values: the factors multiply them, so they are 1.
    roughness: 1,
    metalness: textures.metallic || orm ? 1 : 0,
    normalMap: textures.normal ?? null,
    alphaMap: textures.opacity ?? null,
    transparent: textures.opacity !== undefined,
  });
  material.normalScale.set(1, options.directX ? -1 : 1);
  if (textures.emission) {
    material.emissiveMap = textures.emission;
    material.emissive.set(0xffffff);
  }
  return material;
}

/**
 * Loads the set `name` of `preset` from `base` (a URL ending in /) and builds its material.
 * The emission map is optional (a set that emits nothing may leave it out).
 */
export async function loadTextureSet(
  base: string,
  name: string,
  options: { readonly preset?: PresetName; readonly tileable?: boolean; readonly loader?: TextureLoader } = {},
): Promise<MeshStandardMaterial> {
  const { files, directX } = textureSetFiles(options.preset ?? 'gltf', name);
  const loader = options.loader ?? new TextureLoader();
  const entries = await Promise.all(
    Object.entries(files).map(async ([slot, file]) => {
      const texture = await loader.loadAsync(base + file).catch((e: unknown) => {
        if (slot === 'emission') return undefined;
        throw new Error(`texgraph/three: cannot load the ${slot} map ${base + file}: ${String(e)}`);
      });
      return [slot, texture] as const;
    }),
  );
  return textureSetMaterial(Object.fromEntries(entries.filter(([, t]) => t)), { directX, tileable: options.tileable });
}
