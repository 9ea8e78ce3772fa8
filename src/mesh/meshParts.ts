/**
 * Merges the parts a file is made of (glTF primitives, OBJ groups) into one SurfaceMesh,
 * checking each: finite positions, indices inside its vertices, unit normals (computed
 * where the file has none or gives a zero or non-finite one).
 */
import { MeshError } from './meshError';
import { boundsOf, type SurfaceMesh } from './surfaceMesh';
import { vertexNormals } from './vertexNormals';

/** One part in object space (transforms already applied). */
export interface MeshPart {
  /** How messages name it: 'mesh "Body", primitive 0'. */
  readonly label: string;
  readonly positions: Float32Array;
  readonly normals: Float32Array | null;
  readonly uvs: Float32Array | null;
  readonly tangents: Float32Array | null;
  readonly indices: Uint32Array;
  /** For computed normals: the vertex each one shares its normal with (OBJ's split vertices). */
  readonly sharedNormals?: Uint32Array;
}

/** Checks the parts and merges them; `warnings` gains a line for each part without uvs among parts with them. */
export function mergeParts(file: string, parts: readonly MeshPart[], warnings: string[]): SurfaceMesh {
  if (parts.length === 0 || parts.every((p) => p.indices.length === 0))
    throw new MeshError(`${file}: no triangles (the file has no triangle meshes)`, file);
  let vertexCount = 0;
  let indexCount = 0;
  for (const part of parts) {
    checkPart(file, part);
    vertexCount += part.positions.length / 3;
    indexCount += part.indices.length;
  }
  const anyUvs = parts.some((p) => p.uvs);
  const allTangents = parts.every((p) => p.tangents);
  const positions = new Float32Array(vertexCount * 3);
  const normals = new Float32Array(vertexCount * 3);
  const uvs = anyUvs ? new Float32Array(vertexCount * 2) : null;
  const tangents = allTangents ? new Float32Array(vertexCount * 4) : null;
  const indices = new Uint32Array(indexCount);
  let base = 0;
  let at = 0;
  for (const part of parts) {
    positions.set(part.positions, base * 3);
    normals.set(partNormals(part), base * 3);
    if (uvs) {
      if (part.uvs) uvs.set(part.uvs, base * 2);
      else warnings.push(`${file}: ${part.label} has no texture coordinates (TEXCOORD_0); they are (0, 0)`);
    }
    if (tangents && part.tangents) tangents.set(part.tangents, base * 4);
    for (let i = 0; i < part.indices.length; i++) indices[at + i] = part.indices[i] + base;
    at += part.indices.length;
    base += part.positions.length / 3;
  }
  return { name: file, positions, normals, uvs, tangents, indices, bounds: boundsOf(positions) };
}

function checkPart(file: string, part: MeshPart): void {
  const count = part.positions.length / 3;
  for (let i = 0; i < part.positions.length; i++)
    if (!Number.isFinite(part.positions[i]))
      throw new MeshError(
        `${file}: ${part.label}: vertex ${Math.floor(i / 3)} has a position that is not a finite number (${part.positions[i]})`,
        file,
      );
  for (let i = 0; i < part.indices.length; i++)
    if (part.indices[i] >= count)
      throw new MeshError(
        `${file}: ${part.label}: triangle ${Math.floor(i / 3)} uses vertex ${part.indices[i]}, but there are only ${count}`,
        file,
      );
}

/** The part's normals, unit length; computed where the file has none or a bad one. */
function partNormals(part: MeshPart): Float32Array {
  const given = part.normals;
  if (!given) return vertexNormals(part.positions, part.indices, part.sharedNormals);
  const out = new Float32Array(given.length);
  let computed: Float32Array | null = null;
  for (let i = 0; i < given.length; i += 3) {
    const length = Math.hypot(given[i], given[i + 1], given[i + 2]);
    if (length > 0 && Number.isFinite(length)) {
      out[i] = given[i] / length;
      out[i + 1] = given[i + 1] / length;
      out[i + 2] = given[i + 2] / length;
    } else {
      computed ??= vertexNormals(part.positions, part.indices, part.sharedNormals);
      out[i] = computed[i];
      out[i + 1] = computed[i + 1];
      out[i + 2] = computed[i + 2];
    }
  }
  return out;
}
