/** Mesh files made by the tests with @gltf-transform/core: GLB and .gltf + .bin, and OBJ text. */
import { Document, WebIO, type Node as GltfNode } from '@gltf-transform/core';
import type { MeshFile } from '../../src/mesh';

export interface PrimitiveSpec {
  positions: number[];
  indices?: number[];
  normals?: number[];
  uvs?: number[];
  tangents?: number[];
  mode?: number;
}

export interface NodeSpec {
  name?: string;
  primitives: PrimitiveSpec[];
  translation?: [number, number, number];
  scale?: [number, number, number];
  rotation?: [number, number, number, number];
  children?: NodeSpec[];
  meshName?: string;
}

/** A document with one scene of the given nodes. */
export function gltfDocument(nodes: NodeSpec[]): Document {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const scene = doc.createScene('scene');
  doc.getRoot().setDefaultScene(scene);
  const build = (spec: NodeSpec): GltfNode => {
    const mesh = doc.createMesh(spec.meshName ?? spec.name ?? '');
    for (const p of spec.primitives) {
      const prim = doc.createPrimitive();
      const attr = (type: 'VEC2' | 'VEC3' | 'VEC4', values: number[]) =>
        doc.createAccessor().setType(type).setArray(new Float32Array(values)).setBuffer(buffer);
      prim.setAttribute('POSITION', attr('VEC3', p.positions));
      if (p.normals) prim.setAttribute('NORMAL', attr('VEC3', p.normals));
      if (p.uvs) prim.setAttribute('TEXCOORD_0', attr('VEC2', p.uvs));
      if (p.tangents) prim.setAttribute('TANGENT', attr('VEC4', p.tangents));
      if (p.indices)
        prim.setIndices(doc.createAccessor().setType('SCALAR').setArray(new Uint32Array(p.indices)).setBuffer(buffer));
      if (p.mode !== undefined) prim.setMode(p.mode as never);
      mesh.addPrimitive(prim);
    }
    const node = doc.createNode(spec.name ?? '').setMesh(mesh);
    if (spec.translation) node.setTranslation(spec.translation);
    if (spec.scale) node.setScale(spec.scale);
    if (spec.rotation) node.setRotation(spec.rotation);
    for (const child of spec.children ?? []) node.addChild(build(child));
    return node;
  };
  for (const spec of nodes) scene.addChild(build(spec));
  return doc;
}

export async function glbFile(name: string, doc: Document): Promise<MeshFile> {
  return { name, bytes: await new WebIO().writeBinary(doc) };
}

/** A .gltf and its buffer files (the buffer named `<base>.bin`). */
export async function gltfFiles(name: string, doc: Document): Promise<MeshFile[]> {
  const { json, resources } = await new WebIO().writeJSON(doc, { basename: name.replace(/\.gltf$/, '') });
  return [
    { name, bytes: new TextEncoder().encode(JSON.stringify(json)) },
    ...Object.entries(resources).map(([uri, bytes]) => ({ name: uri, bytes })),
  ];
}

export function objFile(name: string, text: string): MeshFile {
  return { name, bytes: new TextEncoder().encode(text) };
}

/** One triangle in the z = 0 plane, facing +z. */
export const TRIANGLE: PrimitiveSpec = { positions: [0, 0, 0, 1, 0, 0, 0, 1, 0], indices: [0, 1, 2] };

/** A unit quad in z = 0 (two triangles), with uvs and normals. */
export const QUAD: PrimitiveSpec = {
  positions: [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0],
  normals: [0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1],
  uvs: [0, 1, 1, 1, 1, 0, 0, 0],
  indices: [0, 1, 2, 0, 2, 3],
};
