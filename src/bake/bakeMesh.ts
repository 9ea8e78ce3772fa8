/**
 * The mesh a bake draws and its GLB stores: positions, unit normals, glTF UVs, unit tangents
 * with w = ±1 and indices. Tangents are the file's when it has them, else MikkTSpace's (the
 * tangent space normal-map bakers and glTF use; Mikkelsen 2008), computed on GL-convention
 * UVs (v up the image) so that b = w n x t points up the image, as glTF reads a normal map.
 * MikkTSpace takes unwelded triangles; its corners are welded back per vertex and tangent.
 */
import type { MeshBounds, SurfaceMesh } from '../mesh/index';
import { requireUvs } from './uvChecks';

/** MikkTSpace over unwelded triangles: positions, normals (3 floats a corner), uvs (2) -> tangents (4: xyz, w). */
export type TangentGenerator = (positions: Float32Array, normals: Float32Array, uvs: Float32Array) => Float32Array;

export interface BakeMesh {
  readonly name: string;
  readonly positions: Float32Array;
  readonly normals: Float32Array;
  /** glTF's TEXCOORD_0: v = 0 at the image's top. */
  readonly uvs: Float32Array;
  readonly tangents: Float32Array;
  readonly indices: Uint32Array;
  readonly bounds: MeshBounds;
}

/** The mesh with unit normals and tangents (generated when it has none); a BakeError when it has no UVs. */
export function bakeMesh(mesh: SurfaceMesh, generate: TangentGenerator): BakeMesh {
  const uvs = requireUvs(mesh);
  const normals = unitRows(mesh.normals, 3);
  if (mesh.tangents) {
    const tangents = unitRows(mesh.tangents, 4);
    fixTangents(tangents, normals);
    return { ...mesh, uvs, normals, tangents };
  }
  const { indices, positions } = mesh;
  const corners = indices.length;
  const p = new Float32Array(corners * 3);
  const n = new Float32Array(corners * 3);
  const uv = new Float32Array(corners * 2);
  for (let c = 0; c < corners; c++) {
    const v = indices[c];
    for (let k = 0; k < 3; k++) {
      p[c * 3 + k] = positions[v * 3 + k];
      n[c * 3 + k] = normals[v * 3 + k];
    }
    uv[c * 2] = uvs[v * 2];
    uv[c * 2 + 1] = 1 - uvs[v * 2 + 1];
  }
  const cornerTangents = generate(p, n, uv);
  if (cornerTangents.length !== corners * 4)
    throw new Error(`MikkTSpace returned ${cornerTangents.length / 4} tangents for ${corners} corners`);
  return { ...weld(mesh, uvs, normals, cornerTangents), name: mesh.name, bounds: mesh.bounds };
}

/** One vertex per original vertex and distinct tangent (MikkTSpace splits vertices only where the tangent space does). */
function weld(
  mesh: SurfaceMesh,
  uvs: Float32Array,
  normals: Float32Array,
  cornerTangents: Float32Array,
): Pick<BakeMesh, 'positions' | 'normals' | 'uvs' | 'tangents' | 'indices'> {
  const { indices } = mesh;
  const vertexCount = mesh.positions.length / 3;
  const corners = indices.length;
  const first = new Int32Array(vertexCount).fill(-1); // the first new vertex of each original one
  const next = new Int32Array(corners); // further new vertices of the same original one, a linked list
  const origin = new Uint32Array(corners);
  const tangents = new Float32Array(corners * 4);
  const out = new Uint32Array(corners);
  let count = 0;
  const same = (w: number, c: number) =>
    tangents[w * 4] === cornerTangents[c * 4] &&
    tangents[w * 4 + 1] === cornerTangents[c * 4 + 1] &&
    tangents[w * 4 + 2] === cornerTangents[c * 4 + 2] &&
    tangents[w * 4 + 3] === cornerTangents[c * 4 + 3];
  for (let c = 0; c < corners; c++) {
    const v = indices[c];
    let w = first[v];
    let last = -1;
    while (w !== -1 && !same(w, c)) {
      last = w;
      w = next[w];
    }
    if (w === -1) {
      w = count++;
      origin[w] = v;
      next[w] = -1;
      tangents.set(cornerTangents.subarray(c * 4, c * 4 + 4), w * 4);
      if (last === -1) first[v] = w;
      else next[last] = w;
    }
    out[c] = w;
  }
  const positions = new Float32Array(count * 3);
  const n = new Float32Array(count * 3);
  const uv = new Float32Array(count * 2);
  for (let w = 0; w < count; w++) {
    const v = origin[w];
    positions.set(mesh.positions.subarray(v * 3, v * 3 + 3), w * 3);
    n.set(normals.subarray(v * 3, v * 3 + 3), w * 3);
    uv.set(uvs.subarray(v * 2, v * 2 + 2), w * 2);
  }
  const t = unitRows(tangents.subarray(0, count * 4), 4);
  fixTangents(t, n);
  return { positions, normals: n, uvs: uv, tangents: t, indices: out };
}

/** Rows of `stride` floats with their first three scaled to unit length (zero rows left as they are). */
function unitRows(values: Float32Array, stride: number): Float32Array {
  const out = values.slice();
  for (let i = 0; i < out.length; i += stride) {
    const l = Math.hypot(out[i], out[i + 1], out[i + 2]);
    if (l > 0) for (let k = 0; k < 3; k++) out[i + k] /= l;
  }
  return out;
}

/** w to exactly ±1, and a zero tangent (a degenerate UV triangle) to a unit vector perpendicular to the normal. */
function fixTangents(tangents: Float32Array, normals: Float32Array): void {
  for (let v = 0; v * 4 < tangents.length; v++) {
    const i = v * 4;
    tangents[i + 3] = tangents[i + 3] < 0 ? -1 : 1;
    if (Math.hypot(tangents[i], tangents[i + 1], tangents[i + 2]) > 0.5) continue;
    const [nx, ny, nz] = [normals[v * 3], normals[v * 3 + 1], normals[v * 3 + 2]];
    // cross(axis, n) with the axis least aligned with n.
    const [ax, ay, az] = Math.abs(ny) < 0.9 ? [0, 1, 0] : [1, 0, 0];
    const t = [ay * nz - az * ny, az * nx - ax * nz, ax * ny - ay * nx];
    const l = Math.hypot(t[0], t[1], t[2]) || 1;
    for (let k = 0; k < 3; k++) tangents[i + k] = t[k] / l;
  }
}
