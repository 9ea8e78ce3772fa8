/** Meshes for the bake's tests, made here: a sphere cut into one UV island per triangle, and the surface point under a texel. */
import type { SurfaceMesh } from '../../src/mesh/index';

/**
 * The unit sphere as a coarse latitude-longitude grid (`segments` x `rings` quads, two
 * triangles each), every triangle its own UV island: a right triangle in its cell of a
 * square grid, inset by a gutter. Vertices are not shared; normals are the smooth ones.
 */
export function islandSphere(segments = 8, rings = 6): SurfaceMesh {
  const point = (i: number, j: number) => {
    const theta = (j / rings - 0.5) * Math.PI;
    const phi = (i / segments) * 2 * Math.PI;
    return [Math.cos(theta) * Math.sin(phi), Math.sin(theta), Math.cos(theta) * Math.cos(phi)];
  };
  const triangles: number[][][] = [];
  for (let j = 0; j < rings; j++)
    for (let i = 0; i < segments; i++) {
      const [a, b, c, d] = [point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1)];
      // Counter-clockwise seen from outside; the poles' degenerate halves are left out.
      if (j > 0) triangles.push([a, b, c]);
      if (j < rings - 1) triangles.push([a, c, d]);
    }
  const cells = Math.ceil(Math.sqrt(triangles.length));
  const gutter = 0.12;
  const positions = new Float32Array(triangles.length * 9);
  const uvs = new Float32Array(triangles.length * 6);
  triangles.forEach((t, k) => {
    positions.set(t.flat(), k * 9);
    const [x, y] = [k % cells, Math.floor(k / cells)];
    const at = (s: number, r: number) => [
      (x + gutter + s * (1 - 2 * gutter)) / cells,
      (y + gutter + r * (1 - 2 * gutter)) / cells,
    ];
    // glTF uvs (v down): the triangle keeps its winding in the atlas seen with v up.
    uvs.set([...at(0, 1), ...at(1, 1), ...at(1, 0)], k * 6);
  });
  const normals = positions.slice();
  for (let i = 0; i < normals.length; i += 3) {
    const l = Math.hypot(normals[i], normals[i + 1], normals[i + 2]);
    for (let c = 0; c < 3; c++) normals[i + c] /= l;
  }
  return {
    name: 'islands.glb',
    positions,
    normals,
    uvs,
    tangents: null,
    indices: Uint32Array.from({ length: triangles.length * 3 }, (_, i) => i),
    bounds: { min: [-1, -1, -1], max: [1, 1, 1] },
  };
}

/** Where a uv lands: the surface point, the triangle's vertices and their barycentric weights (the smallest is `inset`). */
export interface SurfaceHit {
  readonly point: [number, number, number];
  readonly inset: number;
  readonly vertices: readonly [number, number, number];
  readonly weights: readonly [number, number, number];
}

/** An attribute of `stride` floats a vertex interpolated at a hit. */
export function interpolate(values: Float32Array, stride: number, hit: SurfaceHit): number[] {
  return Array.from({ length: stride }, (_, k) =>
    hit.vertices.reduce((sum, v, i) => sum + hit.weights[i] * values[v * stride + k], 0),
  );
}

/**
 * Looks up the object-space point at a glTF uv (u, v), with its smallest barycentric
 * coordinate; null outside every triangle (grown by `slack` in barycentric units).
 */
export function surfaceLocator(
  mesh: Pick<SurfaceMesh, 'positions' | 'uvs' | 'indices'>,
  slack = 0,
): (u: number, v: number) => SurfaceHit | null {
  const uvs = mesh.uvs!;
  const { indices, positions } = mesh;
  // Triangles bucketed by their uv bounding boxes on a GRID x GRID grid.
  const GRID = 64;
  const buckets: number[][] = Array.from({ length: GRID * GRID }, () => []);
  const cell = (x: number) => Math.min(GRID - 1, Math.max(0, Math.floor(x * GRID)));
  for (let t = 0; t < indices.length; t += 3) {
    const us = [0, 1, 2].map((k) => uvs[indices[t + k] * 2]);
    const vs = [0, 1, 2].map((k) => uvs[indices[t + k] * 2 + 1]);
    for (let y = cell(Math.min(...vs)); y <= cell(Math.max(...vs)); y++)
      for (let x = cell(Math.min(...us)); x <= cell(Math.max(...us)); x++) buckets[y * GRID + x].push(t);
  }
  return (u, v) => {
    for (const t of buckets[cell(v) * GRID + cell(u)]) {
      const [a, b, c] = [indices[t], indices[t + 1], indices[t + 2]];
      const [ax, ay, bx, by, cx, cy] = [
        uvs[a * 2],
        uvs[a * 2 + 1],
        uvs[b * 2],
        uvs[b * 2 + 1],
        uvs[c * 2],
        uvs[c * 2 + 1],
      ];
      const area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
      if (area === 0) continue;
      const wb = ((u - ax) * (cy - ay) - (v - ay) * (cx - ax)) / area;
      const wc = ((bx - ax) * (v - ay) - (by - ay) * (u - ax)) / area;
      const wa = 1 - wb - wc;
      if (wa < -slack || wb < -slack || wc < -slack) continue;
      const point = [0, 1, 2].map(
        (k) => wa * positions[a * 3 + k] + wb * positions[b * 3 + k] + wc * positions[c * 3 + k],
      );
      return {
        point: point as [number, number, number],
        inset: Math.min(wa, wb, wc),
        vertices: [a, b, c],
        weights: [wa, wb, wc],
      };
    }
    return null;
  };
}
