import { describe, expect, it } from 'vitest';
import { SHAPES, shapeMesh } from '../../src/render/shapes/shapeMesh';
import type { MeshData } from '../../src/render/Device';

function triangles(mesh: MeshData): number[][] {
  const idx = mesh.indices ?? Uint32Array.from({ length: mesh.positions.length / 3 }, (_, i) => i);
  const out: number[][] = [];
  for (let i = 0; i < idx.length; i += 3) out.push([idx[i], idx[i + 1], idx[i + 2]]);
  return out;
}

const vec = (a: Float32Array, i: number) => [a[i * 3], a[i * 3 + 1], a[i * 3 + 2]];
const sub = (a: number[], b: number[]) => a.map((v, i) => v - b[i]);
const cross = (a: number[], b: number[]) => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
const dot = (a: number[], b: number[]) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

describe('shape meshes', () => {
  it.each(SHAPES)('%s has consistent arrays, unit normals and uvs in [0, 1]', (shape) => {
    const mesh = shapeMesh(shape);
    const n = mesh.positions.length / 3;
    expect(mesh.normals.length).toBe(n * 3);
    expect(mesh.uvs.length).toBe(n * 2);
    for (let i = 0; i < n; i++) expect(Math.hypot(...vec(mesh.normals, i))).toBeCloseTo(1, 5);
    for (const u of mesh.uvs) {
      expect(u).toBeGreaterThanOrEqual(0);
      expect(u).toBeLessThanOrEqual(1);
    }
    if (mesh.indices) for (const i of mesh.indices) expect(i).toBeLessThan(n);
  });

  it.each(['sphere', 'cube', 'cylinder'] as const)(
    '%s winds every triangle counter-clockwise seen from outside',
    (shape) => {
      const mesh = shapeMesh(shape);
      let area = 0;
      for (const [a, b, c] of triangles(mesh)) {
        const pa = vec(mesh.positions, a);
        const face = cross(sub(vec(mesh.positions, b), pa), sub(vec(mesh.positions, c), pa));
        const len = Math.hypot(...face);
        if (len < 1e-9) continue; // degenerate pole triangles of the sphere
        const normal = vec(mesh.normals, a).map((v, i) => v + vec(mesh.normals, b)[i] + vec(mesh.normals, c)[i]);
        expect(dot(face, normal)).toBeGreaterThan(0);
        area += len / 2;
      }
      // Surface area against the closed forms (tessellation loses a little).
      const expected = { sphere: 4 * Math.PI, cube: 24, cylinder: 2 * Math.PI * 2 + 2 * Math.PI }[shape];
      expect(area / expected).toBeGreaterThan(0.99);
      expect(area / expected).toBeLessThanOrEqual(1 + 1e-6);
    },
  );

  it('places solids in object space: sphere radius 1, cube [-1, 1]^3, cylinder radius 1 and |y| <= 1', () => {
    const sphere = shapeMesh('sphere');
    for (let i = 0; i < sphere.positions.length / 3; i++) {
      const p = vec(sphere.positions, i);
      expect(Math.hypot(...p)).toBeCloseTo(1, 5);
      expect(vec(sphere.normals, i)).toEqual(p);
    }
    const cube = shapeMesh('cube');
    for (let i = 0; i < cube.positions.length / 3; i++) {
      const p = vec(cube.positions, i).map(Math.abs);
      expect(Math.max(...p)).toBeCloseTo(1, 6);
      expect(Math.max(...p)).toBeLessThanOrEqual(1);
    }
    const cyl = shapeMesh('cylinder');
    for (let i = 0; i < cyl.positions.length / 3; i++) {
      const [x, y, z] = vec(cyl.positions, i);
      expect(Math.hypot(x, z)).toBeLessThanOrEqual(1 + 1e-6);
      expect(Math.abs(y)).toBeLessThanOrEqual(1);
    }
  });

  it.each(['sphere', 'cube', 'cylinder'] as const)(
    '%s stays closed when displaced: vertices at one place move to one place',
    (shape) => {
      const mesh = shapeMesh(shape);
      // Any displacement d(p) along the normal; a closed mesh must not open along its seams.
      const d = (p: number[]) => 0.3 + 0.2 * Math.sin(3 * p[0] + 2 * p[1] - p[2]);
      const moved = new Map<string, number[]>();
      let shared = 0;
      for (let i = 0; i < mesh.positions.length / 3; i++) {
        const p = vec(mesh.positions, i);
        const n = vec(mesh.normals, i);
        const q = p.map((v, c) => v + n[c] * d(p));
        const key = p.map((v) => Math.round(v * 1e5)).join(',');
        const seen = moved.get(key);
        if (!seen) moved.set(key, q);
        else {
          shared++;
          expect(Math.hypot(...sub(q, seen))).toBeLessThan(1e-5);
        }
      }
      // The seams exist (the check above ran on them): a cube's 12 edges, a cylinder's rims, a sphere's seam and poles.
      expect(shared).toBeGreaterThan(100);
    },
  );

  it.each(['cube', 'cylinder'] as const)(
    '%s keeps flat faces flat: off the seams a face vertex has the face normal',
    (shape) => {
      const mesh = shapeMesh(shape);
      let flat = 0;
      for (let i = 0; i < mesh.positions.length / 3; i++) {
        const p = vec(mesh.positions, i);
        const n = vec(mesh.normals, i);
        // On a cap or a cube face (one coordinate at +-1, the others well inside), the normal is that axis.
        const onFace = [0, 1, 2].filter((c) => Math.abs(Math.abs(p[c]) - 1) < 1e-6);
        const inside =
          shape === 'cube'
            ? p.every((v, c) => onFace.includes(c) || Math.abs(v) < 0.99)
            : Math.hypot(p[0], p[2]) < 0.99;
        if (onFace.length !== 1 || !inside || (shape === 'cylinder' && onFace[0] !== 1)) continue;
        const axis = [0, 0, 0];
        axis[onFace[0]] = Math.sign(p[onFace[0]]);
        expect(n).toEqual(axis);
        flat++;
      }
      expect(flat).toBeGreaterThan(1000);
    },
  );

  it('the slice covers uv [0, 1]^2 with two triangles and position = (u, v, 0)', () => {
    const plane = shapeMesh('slice');
    expect(plane.positions.length).toBe(18);
    for (let i = 0; i < 6; i++) expect(vec(plane.positions, i)).toEqual([plane.uvs[i * 2], plane.uvs[i * 2 + 1], 0]);
    let area = 0;
    for (const [a, b, c] of triangles(plane))
      area +=
        cross(
          sub(vec(plane.positions, b), vec(plane.positions, a)),
          sub(vec(plane.positions, c), vec(plane.positions, a)),
        )[2] / 2;
    expect(area).toBeCloseTo(1, 6);
  });
});
