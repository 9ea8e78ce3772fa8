/**
 * The material as one GLB: a square plane facing +Z carrying the glTF metallic-roughness
 * material with its maps embedded, written with glTF Transform. The image's top row is
 * at +Y and at glTF's v = 0, so the plane shows the texture as texgraph's 2D view does;
 * the tangent is +X (along u) with w = 1, so the normal map's green (+Y, OpenGL) points up
 * the image. A tileable set repeats twice each way on a plane twice the size. A bake puts
 * the material on its own mesh instead (GlbOptions.mesh), with the tangents it was baked with.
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

/** A mesh to carry the material instead of the plane (a bake's): glTF UVs, unit normals and tangents (w = ±1). */
export interface GlbMesh {
  readonly positions: Float32Array;
  readonly normals: Float32Array;
  readonly uvs: Float32Array;
  readonly tangents: Float32Array;
  readonly indices: Uint32Array;
}

export interface GlbOptions {
  readonly name: string;
  /** The mesh to put the material on; the plane when absent. */
  readonly mesh?: GlbMesh;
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
  const attributes = options.mesh ? meshAttributes(options.mesh) : planeAttributes(options.tileable === true);
  const accessor = (type: 'SCALAR' | 'VEC2' | 'VEC3' | 'VEC4', array: Float32Array | Uint16Array | Uint32Array) =>
    doc.createAccessor().setType(type).setArray(array).setBuffer(buffer);
  const position = accessor('VEC3', attributes.positions);
  const normal = accessor('VEC3', attributes.normals);
  const tangent = accessor('VEC4', attributes.tangents);
  const uv = accessor('VEC2', attributes.uvs);
  const indices = accessor('SCALAR', attributes.indices);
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

/** The plane's attributes: corners top-left, top-right, bottom-left, bottom-right (seen from +Z). */
function planeAttributes(tileable: boolean): Omit<GlbMesh, 'indices'> & { readonly indices: Uint16Array } {
  const half = (tileable ? 2 : 1) / 2;
  const xy = [
    [-half, half],
    [half, half],
    [-half, -half],
    [half, -half],
  ];
  return {
    positions: new Float32Array(xy.flatMap(([x, y]) => [x, y, 0])),
    normals: new Float32Array(xy.flatMap(() => [0, 0, 1])),
    tangents: new Float32Array(xy.flatMap(() => [1, 0, 0, 1])),
    uvs: new Float32Array(xy.flatMap(([x, y]) => [x + half, half - y])),
    indices: new Uint16Array([0, 2, 1, 1, 2, 3]),
  };
}

/** A mesh's attributes, its indices 16-bit when they fit. */
function meshAttributes(mesh: GlbMesh): Omit<GlbMesh, 'indices'> & { readonly indices: Uint16Array | Uint32Array } {
  const small = mesh.positions.length / 3 <= 65535;
  return { ...mesh, indices: small ? Uint16Array.from(mesh.indices) : mesh.indices };
}
