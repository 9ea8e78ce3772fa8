/** One file the user gave (dropped, opened, or named on the command line). */
export interface MeshFile {
  /** The file's name with its extension; a .gltf's buffers are found by it. */
  readonly name: string;
  /** The file's contents. */
  readonly bytes: Uint8Array;
}
