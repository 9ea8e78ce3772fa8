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

/** The most triangles a mesh may have: about 1 GB while reading (README, "Your own mesh", has the figures). */
export const MAX_MESH_TRIANGLES = 3_000_000;

/** Throws when `triangles` is past MAX_MESH_TRIANGLES, before anything big is allocated. */
export function checkTriangleCount(file: string, triangles: number): void {
  if (triangles > MAX_MESH_TRIANGLES)
    throw new MeshError(
      `${file}: ${triangles.toLocaleString('en-US')} triangles is more than texgraph takes (${MAX_MESH_TRIANGLES.toLocaleString('en-US')}); decimate the mesh first`,
      file,
    );
}
