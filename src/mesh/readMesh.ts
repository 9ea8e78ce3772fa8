/**
 * Reads a user's mesh file into a SurfaceMesh: a .glb, a .gltf with its .bin and image
 * files, or an .obj (chosen by the GLB magic, then the extension). Every failure is a
 * MeshError saying which file and what is wrong.
 */
import type { SurfaceMesh } from './surfaceMesh';

/** One file the user gave (dropped, opened, or named on the command line). */
export interface MeshFile {
  /** The file's name with its extension; a .gltf's buffers and images are found by it. */
  readonly name: string;
  readonly bytes: Uint8Array;
}

/** What readMesh returns: the mesh and what was left out of it (non-triangle primitives and the like). */
export interface ReadMeshResult {
  readonly mesh: SurfaceMesh;
  /** Human-readable notes, one per thing skipped; empty when nothing was. */
  readonly warnings: readonly string[];
}

/** The most triangles a mesh may have (see the README, "Your own mesh", for the figures). */
export const MAX_MESH_TRIANGLES = 3_000_000;

/** A mesh file that cannot be read; the message names the file and what is wrong. */
export class MeshError extends Error {
  constructor(
    message: string,
    /** The file the message is about. */
    readonly file: string,
  ) {
    super(message);
    this.name = 'MeshError';
  }
}

/**
 * Reads the mesh in `files`: one .glb, one .gltf with the files it names, or one .obj.
 * Non-triangle primitives are skipped (listed in `warnings`); a file with no triangles left
 * is an error.
 */
export async function readMesh(files: readonly MeshFile[]): Promise<ReadMeshResult> {
  void files;
  throw new Error('not yet');
}

/**
 * The key a mesh is cached under and referenced by in a document (`mesh.hash`): the
 * SHA-256 of the file's bytes, lowercase hex. For a .gltf with its files, the SHA-256 of
 * every file sorted by name, each as its name, a zero byte, its length (8 bytes) and its bytes.
 */
export async function hashMeshFiles(files: readonly MeshFile[]): Promise<string> {
  void files;
  throw new Error('not yet');
}
