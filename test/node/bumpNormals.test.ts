/**
 * Exact bump normals (compiler/material.ts) through the real GLSL on Mesa: the shading
 * normal from a height's 3D gradient against the analytic normal of known heights.
 */
import { afterAll, describe, expect, it } from 'vitest';
import type { Shape } from '../../src/render/shapes/shapeMesh';
import { materialProgram, renderFloats } from '../../src/node/renderMaterial';
import { closeSharedDevice } from '../../src/node/sharedDevice';
import { graph } from './graphs';

afterAll(() => closeSharedDevice());

const main = (expr: string) => `void main() {\n    TgMaterial m = tg_material();\n    tg_fragColor = ${expr};\n}\n`;

/** A graph whose Output height is the code node's `float f(vec3 p)`, with bump strength `strength`. */
function heightGraph(code: string, strength: number) {
  return graph(
    [
      ['pos', 'input/position'],
      ['h', 'code', {}, { code }],
      ['out', 'output/surface', { bump_strength: strength }],
    ],
    ['pos.out->h.p', 'h.out->out.height'],
  );
}

/** Per pixel: the bumped normal, the shaded point and the surface normal, as floats. */
function renderNormals(doc: ReturnType<typeof heightGraph>, shape: Shape, size: number) {
  const view = { shape, time: 0 };
  const draw = (expr: string) => renderFloats(materialProgram(doc, view, ['normal'], main(expr)), view, size, size);
  return {
    normal: draw('vec4(m.normal, 1.0)'),
    position: draw('vec4(tg_shadedPosition(), 1.0)'),
    surface: draw('vec4(normalize(tg_normal), 1.0)'),
  };
}

type V = [number, number, number];
const at = (a: Float32Array, i: number): V => [a[i * 4], a[i * 4 + 1], a[i * 4 + 2]];
const norm = (v: V): V => {
  const l = Math.hypot(...v);
  return [v[0] / l, v[1] / l, v[2] / l];
};
const angle = (a: V, b: V) =>
  (Math.acos(Math.min(1, Math.max(-1, a[0] * b[0] + a[1] * b[1] + a[2] * b[2]))) * 180) / Math.PI;

describe('bump normals from the height gradient', () => {
  it('match the analytic normal of a sine height on the plane within 1 degree', () => {
    const A = 0.05;
    const k = 20;
    const s = 1;
    const doc = heightGraph(`float f(vec3 p) { return ${A} * sin(${k}.0 * p.x) * cos(${k}.0 * p.y); }`, s);
    const { normal, position } = renderNormals(doc, 'slice', 128);
    let worst = 0;
    let tilt = 0;
    for (let i = 0; i < 128 * 128; i++) {
      const [x, y] = at(position, i);
      const hx = A * k * Math.cos(k * x) * Math.cos(k * y);
      const hy = -A * k * Math.sin(k * x) * Math.sin(k * y);
      const expected = norm([-s * hx, -s * hy, 1]);
      worst = Math.max(worst, angle(norm(at(normal, i)), expected));
      tilt += angle(expected, [0, 0, 1]);
    }
    expect(tilt / (128 * 128)).toBeGreaterThan(15); // the bump really bends the normal
    expect(worst).toBeLessThan(1);
  });

  it('turn the plane into a hemisphere: a spherical cap height gives the sphere normal within 1 degree', () => {
    const R = 0.4;
    const doc = heightGraph(
      `float f(vec3 p) { vec2 d = p.xy - vec2(0.5); return sqrt(max(${R} * ${R} - dot(d, d), 0.0)); }`,
      1,
    );
    const { normal, position } = renderNormals(doc, 'slice', 128);
    let worst = 0;
    let inside = 0;
    for (let i = 0; i < 128 * 128; i++) {
      const [x, y] = at(position, i);
      const dx = x - 0.5;
      const dy = y - 0.5;
      const r = Math.hypot(dx, dy);
      if (r > 0.85 * R) continue; // away from the rim, where the height has a kink
      inside++;
      const expected: V = [dx / R, dy / R, Math.sqrt(R * R - r * r) / R];
      worst = Math.max(worst, angle(norm(at(normal, i)), expected));
    }
    expect(inside).toBeGreaterThan(5000);
    expect(worst).toBeLessThan(1);
  });

  it('follow the surface-gradient formula with the analytic 3D gradient on a sphere within 1 degree where pixels resolve the bumps', () => {
    const A = 0.04;
    const k = 12;
    const s = 1;
    const N = 256;
    const doc = heightGraph(`float f(vec3 p) { return ${A} * sin(${k}.0 * p.x + 1.0) + ${A} * cos(${k}.0 * p.z); }`, s);
    const { normal, position, surface } = renderNormals(doc, 'sphere', N);
    let worst = 0;
    let resolved = 0;
    let tilt = 0;
    for (let y = 0; y < N - 1; y++) {
      for (let x = 0; x < N - 1; x++) {
        const i = y * N + x;
        const covered = (j: number) => normal[j * 4 + 3] !== 0;
        if (!covered(i) || !covered(i + 1) || !covered(i + N)) continue; // background and silhouette
        // The step follows the pixel footprint, so bumps finer than a few pixels are smoothed
        // (filtered) by design: compare where a pixel spans under a twentieth of a wavelength.
        const p = at(position, i);
        const footprint = Math.max(
          Math.hypot(...at(position, i + 1).map((v, c) => v - p[c])),
          Math.hypot(...at(position, i + N).map((v, c) => v - p[c])),
        );
        if (k * footprint > 0.3) continue;
        resolved++;
        const n = norm(at(surface, i));
        const g: V = [A * k * Math.cos(k * p[0] + 1), 0, -A * k * Math.sin(k * p[2])];
        const gn = g[0] * n[0] + g[1] * n[1] + g[2] * n[2];
        const expected = norm([
          n[0] - s * (g[0] - gn * n[0]),
          n[1] - s * (g[1] - gn * n[1]),
          n[2] - s * (g[2] - gn * n[2]),
        ]);
        worst = Math.max(worst, angle(norm(at(normal, i)), expected));
        tilt += angle(expected, n);
      }
    }
    expect(resolved).toBeGreaterThan(20000); // most of the sphere's disc
    expect(tilt / resolved).toBeGreaterThan(10);
    expect(worst).toBeLessThan(1);
  });
});
