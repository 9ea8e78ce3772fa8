import { describe, expect, it } from 'vitest';
import { DEFAULT_TEXTURE_TRANSFORM, meshFrame, textureSpaceMatrix, type MeshBounds } from '../../src/mesh';

/** A column-major mat4 applied to a point. */
function apply(m: Float32Array, p: readonly number[]): number[] {
  return [0, 1, 2].map((r) => +(m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r]).toFixed(5) + 0);
}

const BOX: MeshBounds = { min: [10, -2, 4], max: [30, 2, 6] }; // centre (20, 0, 5), largest half-extent 10

describe('texture space on a mesh', () => {
  it('normalises to the bounding box by default: the centre to the origin, the largest half-extent to 1', () => {
    const m = textureSpaceMatrix(BOX);
    expect(apply(m, [20, 0, 5])).toEqual([0, 0, 0]);
    expect(apply(m, [30, 2, 6])).toEqual([1, 0.2, 0.1]);
    expect(apply(m, [10, -2, 4])).toEqual([-1, -0.2, -0.1]);
    expect(Array.from(m)).toEqual(Array.from(textureSpaceMatrix(BOX, DEFAULT_TEXTURE_TRANSFORM)));
  });

  it('gives a small and a large copy of a model the same texture positions', () => {
    const small: MeshBounds = { min: [-0.01, -0.02, 0], max: [0.01, 0.02, 0.01] };
    const large: MeshBounds = { min: [-100, -200, 0], max: [100, 200, 100] };
    expect(apply(textureSpaceMatrix(small), [0.01, 0.02, 0.01])).toEqual(
      apply(textureSpaceMatrix(large), [100, 200, 100]),
    );
  });

  it('applies scale, then rotation about x, y, z in that order, then the offset', () => {
    const transform = { offset: [0.5, 0, -1] as const, scale: 2, rotation: [90, 0, 0] as const };
    // (30, 0, 5) -> normalised (1, 0, 0) -> scaled (2, 0, 0) -> unmoved by x -> offset.
    expect(apply(textureSpaceMatrix(BOX, transform), [30, 0, 5])).toEqual([2.5, 0, -1]);
    // (20, 2, 5) -> (0, 0.2, 0) -> (0, 0.4, 0) -> about x by 90: (0, 0, 0.4) -> offset.
    expect(apply(textureSpaceMatrix(BOX, transform), [20, 2, 5])).toEqual([0.5, 0, -0.6]);
    // x then y: (0, 1, 0) -x90-> (0, 0, 1) -y90-> (1, 0, 0).
    const xy = { offset: [0, 0, 0] as const, scale: 1, rotation: [90, 90, 0] as const };
    expect(apply(textureSpaceMatrix(BOX, xy), [20, 10, 5])).toEqual([1, 0, 0]);
    // y then z: (1, 0, 0) -y90-> (0, 0, -1) -z90-> (0, 0, -1); (0, 0, 1) -y90-> (1, 0, 0) -z90-> (0, 1, 0).
    const yz = { offset: [0, 0, 0] as const, scale: 1, rotation: [0, 90, 90] as const };
    expect(apply(textureSpaceMatrix(BOX, yz), [20, 0, 15])).toEqual([0, 1, 0]);
  });

  it('frames the mesh in the unit box the built-in shapes fill, whatever its size and place', () => {
    const m = meshFrame(BOX);
    expect(apply(m, [30, 2, 6])).toEqual([1, 0.2, 0.1]);
    expect(apply(m, [20, 0, 5])).toEqual([0, 0, 0]);
    // A flat or single-point box keeps its size instead of dividing by zero.
    const point = meshFrame({ min: [3, 3, 3], max: [3, 3, 3] });
    expect(apply(point, [4, 3, 3])).toEqual([1, 0, 0]);
  });
});
