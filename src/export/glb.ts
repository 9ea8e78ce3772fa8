/**
 * The material as one GLB: a square plane facing +Z carrying the glTF metallic-roughness
 * material with its maps embedded, written with glTF Transform. The image's top row is
 * at +Y and at glTF's v = 0, so the plane shows the texture as texgraph's 2D view does;
 * the tangent is +X (along u) with w = 1, so the normal map's green (+Y, OpenGL) points up
 * the image. A tileable set repeats twice each way on a plane twice the size.
 */
import { Document, WebIO } from '@gltf-transform/core';

/** The PNG bytes of the maps a glTF material uses (the gltf preset's maps). */
export interface GlbMaps {
  readonly baseColor: Uint8Array;
  readonly orm: Uint8Array;
  readonly normal: Uint8Array;
  /** Absent when the material emits nothing. */
  readonly emission?: Uint8Array;
}

export interface GlbOptions {
  readonly name: string;
  readonly tileable?: boolean;
  /** Whether any pixel of the base colour's alpha is below 1 (alphaMode BLEND). */
  readonly translucent?: boolean;
}

/** GL enums of glTF samplers. */
const REPEAT = 10497;
const CLAMP_TO_EDGE = 33071;

/** The GLB file of the material. */
export async function materialGlb(maps: GlbMaps, options: GlbOptions): Promise<Uint8Array> {
  const doc = new Document();
  doc.getRoot().getAsset().generator = 'texgraph';
  const buffer = doc.createBuffer();
  const repeats = options.tileable ? 2 : 1;
  const half = repeats / 2;
  // Corners: top-left, top-right, bottom-left, bottom-right (seen from +Z).
  const xy = [
    [-half, half],
    [half, half],
    [-half, -half],
    [half, -half],
  ];
  const position = doc
    .createAccessor()
    .setType('VEC3')
    .setArray(new Float32Array(xy.flatMap(([x, y]) => [x, y, 0])))
    .setBuffer(buffer);
  const normal = doc
    .createAccessor()
    .setType('VEC3')
    .setArray(new Float32Array(xy.flatMap(() => [0, 0, 1])))
    .setBuffer(buffer);
  const tangent = doc
    .createAccessor()
    .setType('VEC4')
    .setArray(new Float32Array(xy.flatMap(() => [1, 0, 0, 1])))
    .setBuffer(buffer);
  const uv = doc
    .createAccessor()
    .setType('VEC2')
    .setArray(new Float32Array(xy.flatMap(([x, y]) => [x + half, half - y])))
    .setBuffer(buffer);
  const indices = doc
    .createAccessor()
    .setType('SCALAR')
    .setArray(new Uint16Array([0, 2, 1, 1, 2, 3]))
    .setBuffer(buffer);

  const wrap = options.tileable ? REPEAT : CLAMP_TO_EDGE;
  const texture = (name: string, png: Uint8Array) =>
    doc.createTexture(`${options.name}_${name}`).setImage(png).setMimeType('image/png');
  const material = doc
    .createMaterial(options.name)
    .setBaseColorFactor([1, 1, 1, 1])
    .setMetallicFactor(1)
    .setRoughnessFactor(1)
    .setAlphaMode(options.translucent ? 'BLEND' : 'OPAQUE');
  const orm = texture('occlusionRoughnessMetallic', maps.orm);
  material
    .setBaseColorTexture(texture('baseColor', maps.baseColor))
    .setMetallicRoughnessTexture(orm)
    .setOcclusionTexture(orm)
    .setNormalTexture(texture('normal', maps.normal));
  if (maps.emission) material.setEmissiveTexture(texture('emissive', maps.emission)).setEmissiveFactor([1, 1, 1]);
  for (const info of [
    material.getBaseColorTextureInfo(),
    material.getMetallicRoughnessTextureInfo(),
    material.getOcclusionTextureInfo(),
    material.getNormalTextureInfo(),
    material.getEmissiveTextureInfo(),
  ]) {
    info?.setWrapS(wrap).setWrapT(wrap);
  }

  const primitive = doc
    .createPrimitive()
    .setAttribute('POSITION', position)
    .setAttribute('NORMAL', normal)
    .setAttribute('TANGENT', tangent)
    .setAttribute('TEXCOORD_0', uv)
    .setIndices(indices)
    .setMaterial(material);
  const mesh = doc.createMesh(options.name).addPrimitive(primitive);
  const node = doc.createNode(options.name).setMesh(mesh);
  doc.getRoot().setDefaultScene(doc.createScene(options.name).addChild(node));
  return new WebIO().writeBinary(doc);
}
