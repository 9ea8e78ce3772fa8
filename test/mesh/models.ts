/** Real-looking models made by the tests: a (p, q) torus knot as an indexed tube, with uvs. */
import type { PrimitiveSpec } from './meshFiles';

/**
 * A torus knot tube: `tubular` rings along the curve, `radial` vertices around each, the
 * seam vertices duplicated (the uv wraps there) so the mesh has a real uv seam. No
 * normals: readMesh computes them.
 */
export function torusKnot({ tubular = 256, radial = 24, p = 2, q = 3, radius = 1, tube = 0.3 } = {}): PrimitiveSpec {
  const curve = (t: number): [number, number, number] => {
    const r = radius * (2 + Math.cos((q * t) / p)) * 0.5;
    return [r * Math.cos(t), r * Math.sin(t), radius * Math.sin((q * t) / p) * 0.5];
  };
  const positions: number[] = [];
  const uvs: number[] = [];
  const indices: number[] = [];
  const span = Math.PI * 2 * p;
  for (let i = 0; i <= tubular; i++) {
    const t = (i / tubular) * span;
    const a = curve(t);
    const b = curve(t + 0.01);
    const tangent = b.map((x, k) => x - a[k]);
    const sum = b.map((x, k) => x + a[k]);
    const bi = cross(tangent, sum);
    const n = cross(bi, tangent);
    const bl = Math.hypot(...bi);
    const nl = Math.hypot(...n);
    for (let j = 0; j <= radial; j++) {
      const v = (j / radial) * Math.PI * 2;
      const cx = -tube * Math.cos(v);
      const cy = tube * Math.sin(v);
      for (let k = 0; k < 3; k++) positions.push(a[k] + cx * (n[k] / nl) + cy * (bi[k] / bl));
      uvs.push(i / tubular, j / radial);
    }
  }
  for (let i = 0; i < tubular; i++)
    for (let j = 0; j < radial; j++) {
      const a = i * (radial + 1) + j;
      const b = (i + 1) * (radial + 1) + j;
      indices.push(a, b, a + 1, b, b + 1, a + 1);
    }
  return { positions, uvs, indices };
}

function cross(a: number[], b: number[]): number[] {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}
