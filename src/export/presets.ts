/**
 * Export presets: each engine's maps, packing and file names. `{name}` in a file name is
 * the set's name (the graph's file name by default), `{Name}` the same in PascalCase.
 * Conventions: glTF 2.0 (core spec: baseColor RGBA sRGB; metallicRoughness B metallic,
 * G roughness, with occlusion in R sharing the texture as ORM; normal +Y/OpenGL), Godot 4
 * (StandardMaterial3D: albedo, ORM, OpenGL normal), Unity URP Lit (_BaseMap,
 * _MetallicGlossMap with smoothness in alpha, _BumpMap OpenGL, _OcclusionMap G, _ParallaxMap),
 * Unreal Engine (T_Name_BC / _ORM / _N with DirectX -Y normal), Blender (Principled BSDF,
 * separate maps, OpenGL normal).
 */
import type { MapId } from './maps';

/** One file of a preset. */
export interface PresetFile {
  readonly map: MapId;
  /** File name pattern, with {name} or {Name}. */
  readonly file: string;
  /** What the engine calls the slot (shown in the listing and docs). */
  readonly slot: string;
}

export interface Preset {
  readonly name: PresetName;
  readonly description: string;
  readonly files: readonly PresetFile[];
  /** Also write the Blender Python script that builds the material. */
  readonly blenderScript?: boolean;
}

export const PRESET_NAMES = ['gltf', 'godot4', 'unity-urp', 'unreal', 'blender', 'maps'] as const;
export type PresetName = (typeof PRESET_NAMES)[number];

export const PRESETS: Readonly<Record<PresetName, Preset>> = {
  gltf: {
    name: 'gltf',
    description: 'glTF 2.0: base colour (alpha = opacity), occlusion-roughness-metallic, OpenGL normal, emissive',
    files: [
      { map: 'baseColor', file: '{name}_baseColor.png', slot: 'baseColorTexture' },
      {
        map: 'orm',
        file: '{name}_occlusionRoughnessMetallic.png',
        slot: 'metallicRoughnessTexture + occlusionTexture',
      },
      { map: 'normalOpenGL', file: '{name}_normal.png', slot: 'normalTexture' },
      { map: 'emission', file: '{name}_emissive.png', slot: 'emissiveTexture' },
    ],
  },
  godot4: {
    name: 'godot4',
    description: 'Godot 4 StandardMaterial3D / ORMMaterial3D: albedo, ORM, OpenGL normal, height, emission',
    files: [
      { map: 'baseColor', file: '{name}_albedo.png', slot: 'albedo_texture' },
      { map: 'orm', file: '{name}_orm.png', slot: 'orm_texture' },
      { map: 'normalOpenGL', file: '{name}_normal.png', slot: 'normal_texture' },
      { map: 'height', file: '{name}_height.png', slot: 'heightmap_texture' },
      { map: 'emission', file: '{name}_emission.png', slot: 'emission_texture' },
    ],
  },
  'unity-urp': {
    name: 'unity-urp',
    description:
      'Unity URP Lit: base map, metallic with smoothness in alpha, OpenGL normal, occlusion, height, emission',
    files: [
      { map: 'baseColor', file: '{name}_BaseMap.png', slot: '_BaseMap' },
      { map: 'metallicSmoothness', file: '{name}_MetallicGlossMap.png', slot: '_MetallicGlossMap' },
      { map: 'normalOpenGL', file: '{name}_BumpMap.png', slot: '_BumpMap' },
      { map: 'occlusion', file: '{name}_OcclusionMap.png', slot: '_OcclusionMap' },
      { map: 'height', file: '{name}_ParallaxMap.png', slot: '_ParallaxMap' },
      { map: 'emission', file: '{name}_EmissionMap.png', slot: '_EmissionMap' },
    ],
  },
  unreal: {
    name: 'unreal',
    description: 'Unreal Engine: base colour (alpha = opacity), ORM, DirectX normal, height, emissive',
    files: [
      { map: 'baseColor', file: 'T_{Name}_BC.png', slot: 'Base Color' },
      { map: 'orm', file: 'T_{Name}_ORM.png', slot: 'Ambient Occlusion (R), Roughness (G), Metallic (B)' },
      { map: 'normalDirectX', file: 'T_{Name}_N.png', slot: 'Normal' },
      { map: 'height', file: 'T_{Name}_H.png', slot: 'Height' },
      { map: 'emission', file: 'T_{Name}_E.png', slot: 'Emissive Color' },
    ],
  },
  blender: {
    name: 'blender',
    description: 'Blender Principled BSDF: separate maps and a Python script that builds the material',
    blenderScript: true,
    files: [
      { map: 'baseColor', file: '{name}_base_color.png', slot: 'Base Color, Alpha' },
      { map: 'roughness', file: '{name}_roughness.png', slot: 'Roughness' },
      { map: 'metallic', file: '{name}_metallic.png', slot: 'Metallic' },
      { map: 'normalOpenGL', file: '{name}_normal.png', slot: 'Normal (Normal Map node)' },
      { map: 'height', file: '{name}_height.png', slot: 'Displacement' },
      { map: 'emission', file: '{name}_emission.png', slot: 'Emission Color' },
    ],
  },
  maps: {
    name: 'maps',
    description: 'every map unpacked: just the textures',
    files: [
      { map: 'baseColorRgb', file: '{name}_base_color.png', slot: 'base colour' },
      { map: 'opacity', file: '{name}_opacity.png', slot: 'opacity' },
      { map: 'roughness', file: '{name}_roughness.png', slot: 'roughness' },
      { map: 'metallic', file: '{name}_metallic.png', slot: 'metallic' },
      { map: 'occlusion', file: '{name}_occlusion.png', slot: 'ambient occlusion' },
      { map: 'normalOpenGL', file: '{name}_normal.png', slot: 'normal (OpenGL, +Y)' },
      { map: 'height', file: '{name}_height.png', slot: 'height (16-bit)' },
      { map: 'emission', file: '{name}_emission.png', slot: 'emission' },
    ],
  },
};

/** A set name safe in file names: letters, digits, - and _ (others become _). */
export function setName(raw: string): string {
  const clean = raw.replace(/[^A-Za-z0-9_-]+/g, '_').replace(/^_+|_+$/g, '');
  return clean || 'material';
}

/** A file name pattern filled in for `name`. */
export function fileName(pattern: string, name: string): string {
  const pascal = name
    .split(/[-_]+/)
    .filter(Boolean)
    .map((w) => w[0].toUpperCase() + w.slice(1))
    .join('');
  return pattern.replaceAll('{name}', name).replaceAll('{Name}', pascal || 'Material');
}
