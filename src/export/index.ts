/** Texture-set export on any device: maps and packing, presets and file names, map PNGs, float renders, the set's files, the Blender script, GLB and MaterialX documents. */
export {
  MAPS,
  mapSpec,
  mapChannels,
  mapMain,
  encodeMap,
  encodeMapFrom,
  HEIGHT_IN_NORMAL,
  type Component,
  type ColorSpace,
  type MapId,
  type MapSpec,
} from './maps';
export { PRESETS, PRESET_NAMES, setName, fileName, type Preset, type PresetFile, type PresetName } from './presets';
export { blenderScript } from './blenderScript';
export { materialGlb, type GlbMaps, type GlbMesh, type GlbOptions } from './glb';
export { materialxDocument } from './materialx';
export { encodeMapPng, crc32, pngChunk, pngFile, type MapImage } from './mapPng';
export { renderFloats, type FloatDevice, type FloatOptions, type MaterialProgram } from './renderFloats';
export { setLayout, decodeSet, type SetLayout, type SetImages } from './setLayout';
export {
  renderSetMaps,
  sliceGeometry,
  type SetGeometry,
  type SetLayer,
  type SetProgram,
  type SetRenderOptions,
} from './renderSet';
export {
  textureSet,
  MAX_SET_SIZE,
  type MapSamples,
  type SetFile,
  type SetRenderer,
  type TextureSetOptions,
} from './textureSet';
