/**
 * A user's mesh as texgraph draws and bakes it: one indexed triangle list in object
 * space, every glTF primitive (or OBJ group) merged and node transforms applied. Pure data:
 * no DOM, no GL, no Node built-ins, so the editor, the bake and the CLI share it.
 */

/** An axis-aligned box in object space. */
export interface MeshBounds {
  /** The smallest x, y and z. */
  readonly min: readonly [number, number, number];
  /** The largest x, y and z. */
  readonly max: readonly [number, number, number];
}

/** A mesh ready to draw and bake: see the file comment; readMesh makes one. */
export interface SurfaceMesh {
  /** The file's name (the .glb, .gltf or .obj), for messages and exports. */
  readonly name: string;
  /** Object-space xyz per vertex, node transforms applied, all primitives merged. */
  readonly positions: Float32Array;
  /** Unit xyz per vertex: the file's, or computed (area-weighted) when it has none. */
  readonly normals: Float32Array;
  /**
   * TEXCOORD_0 per vertex (uv), glTF convention: v = 0 at the image's top (an OBJ's vt
   * are flipped to it); null when the file has none. A primitive without them among
   * others with them gets (0, 0) and a warning.
   */
  readonly uvs: Float32Array | null;
  /** xyzw per vertex from the file (w = bitangent sign); null unless every primitive has them. */
  readonly tangents: Float32Array | null;
  /** Triangles: three vertex indices each, counter-clockwise seen from outside. */
  readonly indices: Uint32Array;
  /** The box around every position. */
  readonly bounds: MeshBounds;
}

/** The number of triangles in a mesh. */
export function triangleCount(mesh: Pick<SurfaceMesh, 'indices'>): number {
  return mesh.indices.length / 3;
}

/** The box around xyz positions (all finite; see readMesh). */
export function boundsOf(positions: Float32Array): MeshBounds {
  const min: [number, number, number] = [Infinity, Infinity, Infinity];
  const max: [number, number, number] = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i += 3)
    for (let c = 0; c < 3; c++) {
      const value = positions[i + c];
      if (value < min[c]) min[c] = value;
      if (value > max[c]) max[c] = value;
    }
  return { min, max };
}
