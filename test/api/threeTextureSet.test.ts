/**
 * examples/three/textureSet.js: the MeshStandardMaterial it builds from an exported set
 * reads each file in the colour space texgraph wrote it in, ORM as glTF packs it, and
 * DirectX normals with the green channel flipped back. three runs in Node for materials.
 */
import { describe, expect, it } from 'vitest';
// three is the example's own dev dependency (installed by scripts/ensure.mjs), without types here.
// @ts-expect-error no declaration file for the example's copy of three
import * as THREE from '../../examples/three/node_modules/three/build/three.module.js';
// @ts-expect-error the example is plain JavaScript
import { SET_FILES, setFile, textureSetMaterial } from '../../examples/three/textureSet.js';
import { fileName, PRESETS } from '../../src/export/index';

const textures = () => ({ baseColor: new THREE.Texture(), orm: new THREE.Texture(), normal: new THREE.Texture(), emission: new THREE.Texture() });

describe('three.js texture-set material', () => {
  it('maps base colour and emission as sRGB, ORM to ao/roughness/metalness and the normal as linear data', () => {
    const t = textures();
    const m = textureSetMaterial(THREE, t);
    expect(m.map).toBe(t.baseColor);
    expect(m.map?.colorSpace).toBe(THREE.SRGBColorSpace);
    expect(m.emissiveMap?.colorSpace).toBe(THREE.SRGBColorSpace);
    expect([m.aoMap, m.roughnessMap, m.metalnessMap]).toEqual([t.orm, t.orm, t.orm]);
    expect(t.orm.colorSpace).toBe(THREE.NoColorSpace);
    expect(t.normal.colorSpace).toBe(THREE.NoColorSpace);
    expect([m.roughness, m.metalness]).toEqual([1, 1]);
    expect(m.normalScale.y).toBe(1);
  });

  it('reads an Unreal (DirectX) normal with normalScale.y = -1 and repeats tileable sets', () => {
    const t = textures();
    const m = textureSetMaterial(THREE, t, { directX: SET_FILES.unreal.directX, tileable: true });
    expect(m.normalScale.y).toBe(-1);
    expect(t.baseColor.wrapS).toBe(THREE.RepeatWrapping);
  });

  it('names the files exactly as texgraph export writes them', () => {
    const ours = { gltf: ['baseColor', 'orm', 'normalOpenGL', 'emission'], godot4: ['baseColor', 'orm', 'normalOpenGL', 'emission'], unreal: ['baseColor', 'orm', 'normalDirectX', 'emission'] } as const;
    for (const preset of ['gltf', 'godot4', 'unreal'] as const) {
      const files = SET_FILES[preset];
      const written = ours[preset].map((map) => fileName((PRESETS[preset].files.find((f) => f.map === map) as { file: string }).file, 'wet-stone'));
      expect([files.baseColor, files.orm, files.normal, files.emission].map((p: string) => setFile(p, 'wet-stone'))).toEqual(written);
    }
  });
});
