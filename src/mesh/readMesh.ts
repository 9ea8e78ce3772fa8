/**
 * Reads a user's mesh file into a SurfaceMesh: a .glb, a .gltf with its .bin files, or an
 * .obj (chosen by the GLB magic, then the extension, then the content). Every failure is a
 * MeshError saying which file and what is wrong.
 */
import { sha256 } from '@noble/hashes/sha2.js';
import { bytesToHex } from '@noble/hashes/utils.js';
import { isGlb } from './glbContainer';
import { MeshError } from './meshError';
import { mergeParts } from './meshParts';
import { readGltfParts } from './readGltf';
import { readObjParts } from './readObj';
import type { MeshFile } from './meshFile';
import type { SurfaceMesh } from './surfaceMesh';
import { decodeUtf8, encodeUtf8 } from './utf8';

export { MAX_MESH_TRIANGLES, MeshError } from './meshError';

export type { MeshFile } from './meshFile';

/** What readMesh returns: the mesh and what was left out of it (non-triangle primitives and the like). */
export interface ReadMeshResult {
  /** Every triangle primitive of the file, merged. */
  readonly mesh: SurfaceMesh;
  /** Human-readable notes, one per thing skipped; empty when nothing was. */
  readonly warnings: readonly string[];
}

/** The extensions readMesh takes, for file pickers. */
export const MESH_EXTENSIONS: readonly string[] = ['.glb', '.gltf', '.obj'];

/**
 * Reads the mesh in `files`: one .glb, one .gltf with the files it names, or one .obj
 * (other files given with it are ignored). Non-triangle primitives are skipped (listed in
 * `warnings`); a file with no triangles left is an error.
 */
export async function readMesh(files: readonly MeshFile[]): Promise<ReadMeshResult> {
  const main = mainFile(files);
  const warnings: string[] = [];
  const parts = kindOf(main) === 'obj' ? readObjParts(main, warnings) : await readGltfParts(main, files, warnings);
  const mesh = mergeParts(main.name, parts, warnings);
  return { mesh, warnings };
}

/** The file to read: the .glb, .gltf or .obj among them (a .gltf's .bin files are not meshes). */
function mainFile(files: readonly MeshFile[]): MeshFile {
  if (files.length === 0) throw new MeshError('no file was given', '');
  const meshes = files.filter((f) => kindOf(f) !== null);
  if (meshes.length > 1)
    throw new MeshError(
      `${meshes.map((f) => f.name).join(', ')}: more than one mesh file; give one at a time`,
      meshes[0].name,
    );
  const main = meshes[0] ?? (files.length === 1 ? files[0] : undefined);
  if (!main)
    throw new MeshError(
      `${files.map((f) => f.name).join(', ')}: none of these is a .glb, .gltf or .obj file`,
      files[0].name,
    );
  if (kindOf(main) === null) {
    if (main.bytes.length === 0) throw new MeshError(`${main.name}: the file is empty`, main.name);
    throw new MeshError(`${main.name}: not a glTF or OBJ file`, main.name);
  }
  return main;
}

/** What a file holds, by its magic, extension or first characters; null when no mesh. */
function kindOf(file: MeshFile): 'glb' | 'gltf' | 'obj' | null {
  if (isGlb(file.bytes)) return 'glb';
  const extension = /\.([^./]+)$/.exec(file.name)?.[1]?.toLowerCase();
  if (extension === 'glb') return 'glb';
  if (extension === 'gltf') return 'gltf';
  if (extension === 'obj') return 'obj';
  if (extension === 'bin' || file.bytes.length === 0) return null;
  const head = decodeUtf8(file.bytes.subarray(0, 256)).trimStart();
  if (head.startsWith('{') && head.includes('"asset"')) return 'gltf';
  if (/^(#|v |o |g |mtllib )/.test(head)) return 'obj';
  return null;
}

/**
 * The key a mesh is cached under and referenced by in a document (`mesh.hash`): the
 * SHA-256 of the file's bytes, lowercase hex. For a .gltf with its files, the SHA-256 of
 * every file sorted by name, each as its name, a zero byte, its length (8 bytes, little
 * endian) and its bytes.
 */
export async function hashMeshFiles(files: readonly MeshFile[]): Promise<string> {
  if (files.length === 1) return bytesToHex(sha256(files[0].bytes));
  const hash = sha256.create();
  const sorted = [...files].sort((a, b) => (a.name < b.name ? -1 : a.name > b.name ? 1 : 0));
  for (const file of sorted) {
    hash.update(encodeUtf8(file.name));
    const header = new Uint8Array(9);
    new DataView(header.buffer).setBigUint64(1, BigInt(file.bytes.length), true);
    hash.update(header);
    hash.update(file.bytes);
  }
  return bytesToHex(hash.digest());
}
