/** Texture-set export, pure: maps and packing, presets and file names, the Blender script, GLB and MaterialX documents. */
export {
  MAPS,
  mapSpec,
  mapChannels,
  mapMain,
  encodeMap,
  type Component,
  type ColorSpace,
  type MapId,
  type MapSpec,
} from './maps';
export { PRESETS, PRESET_NAMES, setName, fileName, type Preset, type PresetFile, type PresetName } from './presets';
export { blenderScript } from './blenderScript';
export { materialGlb, type GlbMaps, type GlbOptions } from './glb';
export { materialxDocument } from './materialx';
