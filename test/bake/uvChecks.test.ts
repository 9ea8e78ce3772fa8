import { describe, expect, it } from 'vitest';
import { shapeSurface } from '../../src/bake/bakeShapes';
import { BakeError, outsideShare, overlapShare, requireUvs, uvWarnings } from '../../src/bake/uvChecks';
import { cubeMesh } from '../../src/render/shapes/cubeMesh';

/** Two triangles covering the square [x0, x1] x [y0, y1] of uv space, as uvs and indices starting at vertex `base`. */
const square = (x0: number, y0: number, x1: number, y1: number, base = 0) => ({
  uvs: [x0, y0, x1, y0, x1, y1, x0, y1],
  indices: [base, base + 1, base + 2, base, base + 2, base + 3],
});

describe('checks of the UVs', () => {
  it('refuses a mesh without UVs in words that offer the built-in shapes', () => {
    expect(() => requireUvs({ name: 'statue.obj', uvs: null })).toThrow(BakeError);
    expect(() => requireUvs({ name: 'statue.obj', uvs: null })).toThrow(
      /statue\.obj has no UVs .* bake onto a built-in shape \(sphere, cube or cylinder\)/,
    );
  });

  it('counts the triangles reaching outside [0, 1]', () => {
    const a = square(0, 0, 1, 1);
    const b = square(0.5, 0.5, 1.5, 1, 4);
    expect(outsideShare(new Float32Array([...a.uvs, ...b.uvs]), new Uint32Array([...a.indices, ...b.indices]))).toBe(
      0.5,
    );
  });

  it('counts the texels of a quad split along its diagonal once', () => {
    const a = square(0.1, 0.1, 0.9, 0.9);
    expect(overlapShare(new Float32Array(a.uvs), new Uint32Array(a.indices), 64)).toBe(0);
  });

  it('gives the share of covered texels that two squares overlapping by half cover twice', () => {
    // 32 x 32 texels each, 16 x 32 shared: 512 of 1536 covered texels.
    const a = square(0, 0, 0.5, 0.5);
    const b = square(0.25, 0, 0.75, 0.5, 4);
    const share = overlapShare(
      new Float32Array([...a.uvs, ...b.uvs]),
      new Uint32Array([...a.indices, ...b.indices]),
      64,
    );
    expect(share).toBeCloseTo(1 / 3, 6);
  });

  it('warns of UV triangles outside [0, 1] with their share', () => {
    const a = square(0, 0, 1, 1);
    const b = square(1.2, 0, 1.8, 0.5, 4);
    const uvs = new Float32Array([...a.uvs, ...b.uvs]);
    const warnings = uvWarnings({ name: 'tiled.glb', uvs, indices: new Uint32Array([...a.indices, ...b.indices]) }, 64);
    expect(warnings).toEqual([
      expect.stringMatching(/^50\.0% of the UV triangles of tiled\.glb reach outside \[0, 1\]/),
    ]);
  });

  it('warns of nothing for the bake atlases of the built-in shapes', () => {
    for (const shape of ['sphere', 'cube', 'cylinder'] as const)
      expect(uvWarnings(shapeSurface(shape), 512)).toEqual([]);
  });

  it("warns that all the texels are covered more than once on the preview cube's UVs (every face on the whole [0, 1]²)", () => {
    const cube = cubeMesh(4);
    const warnings = uvWarnings({ name: 'cube.glb', uvs: cube.uvs, indices: cube.indices! }, 256);
    expect(warnings).toEqual([
      expect.stringMatching(/^UV triangles of cube\.glb overlap: 100\.0% of the baked texels are covered twice/),
    ]);
  });
});
