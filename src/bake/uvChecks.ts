/**
 * What a mesh's UVs allow a bake to do, in words: no UVs is an error (there is no atlas to
 * bake into), UVs outside [0, 1] and UV triangles covering the same texels are warnings
 * (the bake still runs; those texels hold one of the surface points that share them).
 * Overlap is counted on a CPU raster of the UV triangles at pixel centres with a top-left
 * rule, so triangles sharing an edge cover its texels once.
 */
import type { SurfaceMesh } from '../mesh/index';

/** A bake the input does not allow; the message says what and what to do instead. */
export class BakeError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'BakeError';
  }
}

/** The mesh's UVs, or a BakeError offering the built-in shapes when it has none. */
export function requireUvs(mesh: Pick<SurfaceMesh, 'name' | 'uvs'>): Float32Array {
  if (mesh.uvs) return mesh.uvs;
  throw new BakeError(
    `${mesh.name} has no UVs (no TEXCOORD_0), so there is no atlas to bake into: unwrap it in a modelling tool ` +
      '(Blender: UV > Smart UV Project) and export it again, or bake onto a built-in shape (sphere, cube or cylinder)',
  );
}

/** The share of UV triangles with a corner outside [0, 1] (those texels wrap or clamp in engines). */
export function outsideShare(uvs: Float32Array, indices: Uint32Array): number {
  let outside = 0;
  const triangles = indices.length / 3;
  for (let t = 0; t < indices.length; t += 3) {
    for (let k = 0; k < 3; k++) {
      const i = indices[t + k] * 2;
      const u = uvs[i],
        v = uvs[i + 1];
      if (!(u >= 0 && u <= 1 && v >= 0 && v <= 1)) {
        outside++;
        break;
      }
    }
  }
  return triangles ? outside / triangles : 0;
}

/** The share of covered texels of a size x size raster of the UV triangles that more than one triangle covers. */
export function overlapShare(uvs: Float32Array, indices: Uint32Array, size: number): number {
  const count = new Uint8Array(size * size);
  for (let t = 0; t < indices.length; t += 3) {
    let ax = uvs[indices[t] * 2] * size,
      ay = uvs[indices[t] * 2 + 1] * size;
    let bx = uvs[indices[t + 1] * 2] * size,
      by = uvs[indices[t + 1] * 2 + 1] * size;
    const cx = uvs[indices[t + 2] * 2] * size,
      cy = uvs[indices[t + 2] * 2 + 1] * size;
    const area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
    if (!(Math.abs(area) > 0)) continue;
    // One winding for every triangle, so a shared edge runs opposite ways in its two triangles.
    if (area < 0) [ax, ay, bx, by] = [bx, by, ax, ay];
    const x0 = Math.max(0, Math.floor(Math.min(ax, bx, cx)));
    const x1 = Math.min(size - 1, Math.ceil(Math.max(ax, bx, cx)));
    const y0 = Math.max(0, Math.floor(Math.min(ay, by, cy)));
    const y1 = Math.min(size - 1, Math.ceil(Math.max(ay, by, cy)));
    for (let y = y0; y <= y1; y++) {
      const py = y + 0.5;
      for (let x = x0; x <= x1; x++) {
        const px = x + 0.5;
        if (
          inside(ax, ay, bx, by, px, py) &&
          inside(bx, by, cx, cy, px, py) &&
          inside(cx, cy, ax, ay, px, py) &&
          count[y * size + x] < 2
        )
          count[y * size + x]++;
      }
    }
  }
  let covered = 0,
    twice = 0;
  for (let i = 0; i < count.length; i++) {
    if (count[i]) covered++;
    if (count[i] > 1) twice++;
  }
  return covered ? twice / covered : 0;
}

/** Whether p is on the inner side of the edge a -> b of a counter-clockwise triangle; on the edge, only one of its two directions owns it. */
function inside(ax: number, ay: number, bx: number, by: number, px: number, py: number): boolean {
  const e = (bx - ax) * (py - ay) - (by - ay) * (px - ax);
  if (e !== 0) return e > 0;
  const dy = by - ay;
  return dy > 0 || (dy === 0 && bx < ax);
}

/** The raster the overlap is counted on: the atlas's size, at most this. */
const OVERLAP_RASTER = 1024;

/** Warnings about a mesh's UVs for a bake at `size`, each a sentence; empty when they are fine. */
export function uvWarnings(mesh: Pick<SurfaceMesh, 'name' | 'uvs' | 'indices'>, size: number): string[] {
  const uvs = requireUvs(mesh);
  const warnings: string[] = [];
  const percent = (share: number) => `${share < 0.001 ? '<0.1' : (share * 100).toFixed(1)}%`;
  const outside = outsideShare(uvs, mesh.indices);
  if (outside > 0)
    warnings.push(
      `${percent(outside)} of the UV triangles of ${mesh.name} reach outside [0, 1]: the bake covers only the atlas ` +
        'inside it, so those parts of the surface show texels of other places',
    );
  const overlap = overlapShare(uvs, mesh.indices, Math.min(size, OVERLAP_RASTER));
  if (overlap > 0)
    warnings.push(
      `UV triangles of ${mesh.name} overlap: ${percent(overlap)} of the baked texels are covered twice, and each ` +
        'holds only one of the surface points that share it (mirrored or stacked UVs show the same texture)',
    );
  return warnings;
}
