/** The mesh layer: a user's mesh as data, reading it, and texture space on it. */
export type { MeshBounds, SurfaceMesh } from './surfaceMesh';
export { boundsOf, triangleCount } from './surfaceMesh';
export type { MeshFile, ReadMeshResult } from './readMesh';
export { MAX_MESH_TRIANGLES, MESH_EXTENSIONS, MeshError, hashMeshFiles, readMesh } from './readMesh';
export type { TextureTransform } from './textureSpace';
export { DEFAULT_TEXTURE_TRANSFORM, meshFrame, textureSpaceMatrix } from './textureSpace';
