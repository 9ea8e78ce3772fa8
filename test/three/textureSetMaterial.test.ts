/**
 * texgraph/three: the MeshStandardMaterial it builds from an exported set reads each file
 * in the colour space texgraph wrote it in, ORM as glTF packs it (one texture for ao,
 * roughness and metalness), grey maps in their own slots, and DirectX normals with the
 * green channel flipped back; the file names are the presets'. three runs in Node for materials.
 */
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { fileName, PRESETS } from '../../src/export/index';
import { textureSetFiles, textureSetMaterial } from '../../src/three';

const texture = () => new THREE.Texture();

describe('texgraph/three texture-set material', () => {
  it('maps base colour and emission as sRGB, ORM to ao/roughness/metalness and the normal as linear data', () => {
    const t = { baseColor: texture(), orm: texture(), normal: texture(), emission: texture() };
    const m = textureSetMaterial(t);
    expect(m).toBeInstanceOf(THREE.MeshStandardMaterial);
    expect(m.map).toBe(t.baseColor);
    expect(m.map?.colorSpace).toBe(THREE.SRGBColorSpace);
    expect(m.emissiveMap?.colorSpace).toBe(THREE.SRGBColorSpace);
    expect(m.emissive.getHex()).toBe(0xffffff);
    expect([m.aoMap, m.roughnessMap, m.metalnessMap]).toEqual([t.orm, t.orm, t.orm]);
    expect(t.orm.colorSpace).toBe(THREE.NoColorSpace);
    expect(t.normal.colorSpace).toBe(THREE.NoColorSpace);
    expect([m.roughness, m.metalness]).toEqual([1, 1]);
    expect(m.normalScale.toArray()).toEqual([1, 1]);
    expect(m.transparent).toBe(false);
  });

  it('puts separate grey maps (blender, maps) in their slots, opacity as the alpha map', () => {
    const t = { roughness: texture(), metallic: texture(), occlusion: texture(), opacity: texture() };
    const m = textureSetMaterial(t);
    expect([m.roughnessMap, m.metalnessMap, m.aoMap, m.alphaMap]).toEqual([
      t.roughness,
      t.metallic,
      t.occlusion,
      t.opacity,
    ]);
    expect(Object.values(t).map((x) => x.colorSpace)).toEqual(Array(4).fill(THREE.NoColorSpace));
    expect(m.transparent).toBe(true);
    // Without a metallic map the material is a dielectric, glTF's default for no texture.
    expect(textureSetMaterial({ baseColor: texture() }).metalness).toBe(0);
  });

  it('reads an Unreal (DirectX) normal with normalScale.y = -1 and repeats tileable sets', () => {
    const t = { baseColor: texture(), normal: texture() };
    const { directX } = textureSetFiles('unreal', 'wet-stone');
    const m = textureSetMaterial(t, { directX, tileable: true });
    expect(directX).toBe(true);
    expect(m.normalScale.toArray()).toEqual([1, -1]);
    expect([t.baseColor.wrapS, t.normal.wrapT]).toEqual([THREE.RepeatWrapping, THREE.RepeatWrapping]);
    expect(textureSetFiles('gltf', 'wet-stone').directX).toBe(false);
  });

  it('names the files exactly as texgraph export writes them', () => {
    const written = (preset: keyof typeof PRESETS, map: string) =>
      fileName(PRESETS[preset].files.find((f) => f.map === map)!.file, 'wet-stone');
    expect(textureSetFiles('gltf', 'wet-stone').files).toEqual({
      baseColor: written('gltf', 'baseColor'),
      orm: written('gltf', 'orm'),
      normal: written('gltf', 'normalOpenGL'),
      emission: written('gltf', 'emission'),
    });
    expect(textureSetFiles('unreal', 'wet-stone').files.normal).toBe('T_WetStone_N.png');
    expect(textureSetFiles('blender', 'wet-stone').files).toMatchObject({
      roughness: 'wet-stone_roughness.png',
      metallic: 'wet-stone_metallic.png',
    });
  });

  it('says why it cannot use a Unity set (smoothness) or an unknown preset', () => {
    expect(() => textureSetFiles('unity-urp', 'x')).toThrow(/smoothness.*export gltf/);
    expect(() => textureSetFiles('nope' as 'gltf', 'x')).toThrow(/no preset "nope"; use one of gltf/);
  });
});
