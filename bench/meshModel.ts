// A generated model for the mesh benches: a bumpy UV sphere of about `triangles`
// triangles (positions, normals, uvs, indices), written as a GLB or as OBJ text.
import { Document, WebIO } from '@gltf-transform/core';

interface Model {
  readonly positions: Float32Array;
  readonly normals: Float32Array;
  readonly uvs: Float32Array;
  readonly indices: Uint32Array;
}

function bumpySphere(triangles: number): Model {
  const rings = Math.max(2, Math.round(Math.sqrt(triangles / 4)));
  const segments = rings * 2;
  const count = (segments + 1) * (rings + 1);
  const positions = new Float32Array(count * 3);
  const normals = new Float32Array(count * 3);
  const uvs = new Float32Array(count * 2);
  let k = 0;
  for (let j = 0; j <= rings; j++)
    for (let i = 0; i <= segments; i++) {
      const theta = (j / rings) * Math.PI;
      const phi = (i / segments) * Math.PI * 2;
      const n = [Math.sin(theta) * Math.sin(phi), Math.cos(theta), Math.sin(theta) * Math.cos(phi)];
      const r = 1 + 0.05 * Math.sin(phi * 12) * Math.sin(theta * 9);
      for (let c = 0; c < 3; c++) {
        positions[k * 3 + c] = n[c] * r;
        normals[k * 3 + c] = n[c];
      }
      uvs[k * 2] = i / segments;
      uvs[k * 2 + 1] = j / rings;
      k++;
    }
  const indices = new Uint32Array(segments * rings * 6);
  let t = 0;
  for (let j = 0; j < rings; j++)
    for (let i = 0; i < segments; i++) {
      const a = j * (segments + 1) + i;
      const b = a + segments + 1;
      indices.set([a, b, a + 1, b, b + 1, a + 1], t);
      t += 6;
    }
  return { positions, normals, uvs, indices };
}

export async function modelGlb(triangles: number): Promise<Uint8Array> {
  const m = bumpySphere(triangles);
  const doc = new Document();
  const buffer = doc.createBuffer();
  const accessor = (type: 'VEC2' | 'VEC3' | 'SCALAR', array: Float32Array | Uint32Array) =>
    doc.createAccessor().setType(type).setArray(array).setBuffer(buffer);
  const prim = doc
    .createPrimitive()
    .setAttribute('POSITION', accessor('VEC3', m.positions))
    .setAttribute('NORMAL', accessor('VEC3', m.normals))
    .setAttribute('TEXCOORD_0', accessor('VEC2', m.uvs))
    .setIndices(accessor('SCALAR', m.indices));
  const scene = doc.createScene();
  scene.addChild(doc.createNode().setMesh(doc.createMesh().addPrimitive(prim)));
  return new WebIO().writeBinary(doc);
}

/** OBJ text: v, vt and vn lines, then one "f a/a/a b/b/b c/c/c" per triangle. */
export function modelObj(triangles: number): string {
  const m = bumpySphere(triangles);
  const lines: string[] = [];
  const f = (x: number) => x.toFixed(6);
  for (let v = 0; v < m.positions.length / 3; v++)
    lines.push(`v ${f(m.positions[v * 3])} ${f(m.positions[v * 3 + 1])} ${f(m.positions[v * 3 + 2])}`);
  for (let v = 0; v < m.uvs.length / 2; v++) lines.push(`vt ${f(m.uvs[v * 2])} ${f(m.uvs[v * 2 + 1])}`);
  for (let v = 0; v < m.normals.length / 3; v++)
    lines.push(`vn ${f(m.normals[v * 3])} ${f(m.normals[v * 3 + 1])} ${f(m.normals[v * 3 + 2])}`);
  for (let t = 0; t < m.indices.length; t += 3) {
    const [a, b, c] = [m.indices[t] + 1, m.indices[t + 1] + 1, m.indices[t + 2] + 1];
    lines.push(`f ${a}/${a}/${a} ${b}/${b}/${b} ${c}/${c}/${c}`);
  }
  return lines.join('\n') + '\n';
}
