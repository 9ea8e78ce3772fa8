/**
 * texgraph's three.js helper (`import { ... } from 'texgraph/three'`): a MeshStandardMaterial
 * from a texture set texgraph exported, with each preset's file names and each map's colour
 * space. three is an optional peer dependency: only this entry point imports it.
 */
export {
  loadTextureSet,
  textureSetFiles,
  textureSetMaterial,
  type TextureSetOptions,
  type TextureSetSlot,
  type TextureSetTextures,
} from './three/textureSetMaterial';
export { PRESET_NAMES, type PresetName } from './export/presets';
