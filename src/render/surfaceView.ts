/** What a render shows (shape or mesh, camera, slice, time) and the vertex-stage uniforms that say so. */
import type { TextureTransform } from '../graph/types';
import type { SurfaceMesh } from '../mesh/surfaceMesh';
import { meshFrame, textureSpaceMatrix } from '../mesh/textureSpace';
import type { UniformInput } from './Device';
import type { Shape } from './shapes/shapeMesh';
import { viewProjection, type OrbitCamera } from './OrbitCamera';
import { framedCamera, framedMeshCamera } from './framedCamera';
import { litSolidSources, litSolidUniforms } from './litSolid';
import { meshVertexShader, sliceVertexShader, shapeVertexShader } from './vertexShaders';

/** A user's mesh in a view, and how the texture sits on it. */
export interface ViewMesh {
  readonly mesh: SurfaceMesh;
  /** The document's mesh.transform; the bounding-box normalisation alone when absent. */
  readonly transform?: TextureTransform;
  /** Whether the graph's displacement moves its vertices (meshDisplacement.ts displacesMesh); false when absent. */
  readonly displace?: boolean;
}

/** A view of a texture: the 2D slice, a solid or a user's mesh under the orbit camera. */
export interface SurfaceView {
  /** With `mesh`, a solid shape ('sphere' by convention): the mesh is drawn instead. */
  readonly shape: Shape;
  /** A user's mesh drawn instead of the shape (lit and framed as the solids); never with shape 'slice'. */
  readonly mesh?: ViewMesh;
  /** Seconds, passed as tg_time. */
  readonly time?: number;
  /** Solids only; when absent, DEFAULT_CAMERA's angles at the distance that frames the shape whole (framedCamera). */
  readonly camera?: OrbitCamera;
  /** Plane only: the texture-space rectangle [x, y, width, height] the image shows; [0, 0, 1, 1] when absent. */
  readonly sliceRect?: readonly [number, number, number, number];
  /** Plane only: the z of the slice; 0 when absent. */
  readonly sliceDepth?: number;
}

/** A rectangle [x, y, width, height] in GL pixel coordinates (y up from the bottom row). */
export type PixelRect = readonly [number, number, number, number];

/** The tg_tile value that draws pixel rectangle `tile` of a width x height image into a tile-sized viewport. */
export function tileTransform(width: number, height: number, tile: PixelRect): [number, number, number, number] {
  const [x, y, w, h] = tile;
  return [width / w, height / h, (width - 2 * x - w) / w, (height - 2 * y - h) / h];
}

/**
 * The vertex shader for a view; `displacement` is the compiler's `tg_displacement()` GLSL
 * (solids only). `fixedDepth` bakes the slice's depth into the source (see
 * sliceVertexShader): right for one-off renders, wrong for a depth slider.
 */
export function viewVertexShader(
  view: SurfaceView,
  displacement?: string,
  options: { readonly fixedDepth?: boolean } = {},
): string {
  if (view.mesh) return meshVertexShader(view.mesh.displace ? displacement : undefined);
  if (view.shape !== 'slice') return shapeVertexShader(displacement);
  return sliceVertexShader(options.fixedDepth ? (view.sliceDepth ?? 0) : undefined);
}

/**
 * Both program sources for showing `fragmentSource` in `view`: the slice as it
 * is, a solid displaced by `vertexChunk` (the compiler's vertex stage without main) and
 * lit like the main preview (litSolid). Pair with viewUniforms.
 */
export function viewSources(
  view: SurfaceView,
  fragmentSource: string,
  vertexChunk?: string,
  options: { readonly fixedDepth?: boolean } = {},
): { readonly vertexSource: string; readonly fragmentSource: string } {
  if (view.mesh) return litSolidSources(fragmentSource, view.mesh.displace ? vertexChunk : undefined, { mesh: true });
  if (view.shape !== 'slice') return litSolidSources(fragmentSource, vertexChunk);
  return { vertexSource: viewVertexShader(view, undefined, options), fragmentSource };
}

/** Vertex-stage uniforms (and tg_time) for drawing `tile` of a width x height image of `view`; for solids also viewSources' light. */
export function viewUniforms(
  view: SurfaceView,
  width: number,
  height: number,
  tile: PixelRect = [0, 0, width, height],
): Record<string, UniformInput> {
  const uniforms: Record<string, UniformInput> = {
    tg_time: { type: 'float', value: view.time ?? 0 },
    tg_tile: { type: 'vec4', value: tileTransform(width, height, tile) },
  };
  if (view.mesh) {
    const { mesh, transform } = view.mesh;
    const camera = view.camera ?? framedMeshCamera(mesh, width / height);
    uniforms.tg_viewProjection = { type: 'mat4', value: viewProjection(camera, width / height) };
    uniforms.tg_model = { type: 'mat4', value: meshFrame(mesh.bounds) };
    uniforms.tg_textureSpace = { type: 'mat4', value: textureSpaceMatrix(mesh.bounds, transform) };
    Object.assign(uniforms, litSolidUniforms(camera));
  } else if (view.shape === 'slice') {
    uniforms.tg_sliceRect = { type: 'vec4', value: view.sliceRect ?? [0, 0, 1, 1] };
    uniforms.tg_sliceDepth = { type: 'float', value: view.sliceDepth ?? 0 };
  } else {
    const camera = view.camera ?? framedCamera(view.shape, width / height);
    uniforms.tg_viewProjection = { type: 'mat4', value: viewProjection(camera, width / height) };
    Object.assign(uniforms, litSolidUniforms(camera));
  }
  return uniforms;
}
