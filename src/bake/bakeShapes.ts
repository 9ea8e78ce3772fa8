/**
 * The built-in solids as meshes to bake onto. Their preview UVs give every cube face, and
 * both cylinder caps and its side, the whole [0, 1]² (fine for a uv-driven texture, useless
 * as an atlas: every texel would hold six points), so a bake lays them out without overlap:
 * the cube's faces as a 3 x 2 grid of squares, the cylinder's side along the top half and
 * its caps as two discs below, each island inset by a gutter that padding fills. The
 * sphere's latitude-longitude UVs are an atlas already.
 */
import { cubeMesh } from '../render/shapes/cubeMesh';
import { cylinderMesh } from '../render/shapes/cylinderMesh';
import type { MeshData } from '../render/Device';
import { sphereMesh } from '../render/shapes/sphereMesh';
import type { Shape } from '../render/shapes/shapeMesh';
import type { SurfaceMesh } from '../mesh/index';

/** Space between an island and its cell's edge, in UV units. */
const GUTTER = 1 / 64;

/** A built-in solid as a SurfaceMesh with a bake atlas, its UVs in glTF's convention (v = 0 at the image's top). */
export function shapeSurface(shape: Exclude<Shape, 'slice'>): SurfaceMesh {
  const data = shape === 'sphere' ? sphereMesh() : shape === 'cube' ? cubeAtlas() : cylinderAtlas();
  if (!data.indices) throw new Error(`the ${shape} mesh has no indices`);
  const uvs = data.uvs.slice();
  for (let i = 1; i < uvs.length; i += 2) uvs[i] = 1 - uvs[i];
  const min: [number, number, number] = [Infinity, Infinity, Infinity];
  const max: [number, number, number] = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < data.positions.length; i += 3)
    for (let k = 0; k < 3; k++) {
      min[k] = Math.min(min[k], data.positions[i + k]);
      max[k] = Math.max(max[k], data.positions[i + k]);
    }
  return {
    name: shape,
    positions: data.positions,
    normals: data.normals,
    uvs,
    tangents: null,
    indices: data.indices,
    bounds: { min, max },
  };
}

/** Maps vertices [from, to) of `uvs` (GL convention) from [0, 1]² into the cell [x, y, size, size], inset by the gutter. */
function place(uvs: Float32Array, from: number, to: number, x: number, y: number, width: number, height: number): void {
  for (let k = from; k < to; k++) {
    uvs[k * 2] = x + GUTTER + uvs[k * 2] * (width - 2 * GUTTER);
    uvs[k * 2 + 1] = y + GUTTER + uvs[k * 2 + 1] * (height - 2 * GUTTER);
  }
}

/** The cube with face f in column f mod 3, row f / 3 of a grid of squares a third wide (the top two thirds of the atlas). */
function cubeAtlas(): MeshData {
  const mesh = cubeMesh();
  const uvs = mesh.uvs.slice();
  const perFace = mesh.positions.length / 3 / 6;
  for (let f = 0; f < 6; f++)
    place(uvs, f * perFace, (f + 1) * perFace, (f % 3) / 3, 1 - (Math.floor(f / 3) + 1) / 3, 1 / 3, 1 / 3);
  return { ...mesh, uvs };
}

/** The cylinder's side over the top half (u around, v up) and its top and bottom caps as discs in the bottom half's two squares. */
function cylinderAtlas(): MeshData {
  const segments = 96,
    rows = 48;
  const mesh = cylinderMesh(segments, rows);
  const uvs = mesh.uvs.slice();
  const vertices = mesh.positions.length / 3;
  // cylinderMesh lays out the side (a column of rows + 1 vertices per segment and one more), then the top cap, then the bottom one.
  const side = (segments + 1) * (rows + 1);
  const cap = (vertices - side) / 2;
  place(uvs, 0, side, 0, 0.5, 1, 0.5);
  place(uvs, side, side + cap, 0, 0, 0.5, 0.5);
  place(uvs, side + cap, vertices, 0.5, 0, 0.5, 0.5);
  return { ...mesh, uvs };
}
