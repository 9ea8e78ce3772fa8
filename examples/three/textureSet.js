// A three.js MeshStandardMaterial from a texture set written by `texgraph export`
// (presets gltf, godot4 and unreal: base colour, ORM, normal, emission). Each map gets
// the colour space its file holds (base colour and emission sRGB, the rest linear data),
// the ORM file serves as aoMap, roughnessMap and metalnessMap (three reads R, G and B of
// them, as glTF does), and a DirectX normal (Unreal) is read with normalScale.y = -1.
//
//   import * as THREE from 'three';
//   import { loadTextureSet } from './textureSet.js';
//   const material = await loadTextureSet(THREE, 'rust/', 'rust', { preset: 'gltf' });
//   mesh.material = material; // the mesh needs uv (and uv for the aoMap: three r152+ uses uv)

/** File names per preset: base colour, ORM, normal, emission. */
export const SET_FILES = {
  gltf: {
    baseColor: '{name}_baseColor.png',
    orm: '{name}_occlusionRoughnessMetallic.png',
    normal: '{name}_normal.png',
    emission: '{name}_emissive.png',
    directX: false,
  },
  godot4: {
    baseColor: '{name}_albedo.png',
    orm: '{name}_orm.png',
    normal: '{name}_normal.png',
    emission: '{name}_emission.png',
    directX: false,
  },
  unreal: {
    baseColor: 'T_{Name}_BC.png',
    orm: 'T_{Name}_ORM.png',
    normal: 'T_{Name}_N.png',
    emission: 'T_{Name}_E.png',
    directX: true,
  },
};

/** A preset file name pattern filled in for a set name (as texgraph names the files). */
export function setFile(pattern, name) {
  const pascal = name
    .split(/[-_]+/)
    .filter(Boolean)
    .map((w) => w[0].toUpperCase() + w.slice(1))
    .join('');
  return pattern.replaceAll('{name}', name).replaceAll('{Name}', pascal || 'Material');
}

/**
 * The material from loaded textures { baseColor, orm, normal, emission? } of a set.
 * `directX` flips the normal's green channel back; `tileable` sets repeat wrapping.
 */
export function textureSetMaterial(THREE, textures, { directX = false, tileable = false, transparent = false } = {}) {
  const data = [textures.orm, textures.normal];
  for (const t of [textures.baseColor, textures.emission].filter(Boolean)) t.colorSpace = THREE.SRGBColorSpace;
  for (const t of data) t.colorSpace = THREE.NoColorSpace;
  for (const t of Object.values(textures).filter(Boolean)) {
    // texgraph's maps have their top row at v = 1 in three's convention (flipY, the default
    // for TextureLoader), the same as the GLB's v = 0 in glTF's.
    if (tileable) t.wrapS = t.wrapT = THREE.RepeatWrapping;
    t.needsUpdate = true;
  }
  const material = new THREE.MeshStandardMaterial({
    map: textures.baseColor,
    aoMap: textures.orm,
    roughnessMap: textures.orm,
    metalnessMap: textures.orm,
    roughness: 1,
    metalness: 1,
    normalMap: textures.normal,
    transparent,
  });
  material.normalScale.set(1, directX ? -1 : 1);
  if (textures.emission) {
    material.emissiveMap = textures.emission;
    material.emissive.set(0xffffff);
  }
  return material;
}

/** Loads the set `name` of `preset` from `base` (a URL folder ending in /) with three's TextureLoader. */
export async function loadTextureSet(THREE, base, name, { preset = 'gltf', tileable = false } = {}) {
  const files = SET_FILES[preset];
  if (!files) throw new Error(`loadTextureSet: no preset "${preset}" (one of ${Object.keys(SET_FILES).join(', ')})`);
  const loader = new THREE.TextureLoader();
  const load = (pattern) => loader.loadAsync(base + setFile(pattern, name));
  const [baseColor, orm, normal, emission] = await Promise.all([
    load(files.baseColor),
    load(files.orm),
    load(files.normal),
    load(files.emission).catch(() => undefined),
  ]);
  return textureSetMaterial(THREE, { baseColor, orm, normal, emission }, { directX: files.directX, tileable });
}
