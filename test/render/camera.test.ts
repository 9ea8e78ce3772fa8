import { describe, expect, it } from 'vitest';
import { cameraEye, DEFAULT_CAMERA, viewProjection } from '../../src/render/OrbitCamera';
import { transform } from '../../src/render/mat4';
import { tileTransform } from '../../src/render/surfaceView';

const ndc = (c: number[]) => [c[0] / c[3], c[1] / c[3], c[2] / c[3]];

describe('OrbitCamera', () => {
  it('puts the eye at the orbit distance and the origin at the image centre', () => {
    const eye = cameraEye(DEFAULT_CAMERA);
    expect(Math.hypot(...eye)).toBeCloseTo(DEFAULT_CAMERA.distance, 6);
    const centre = ndc(transform(viewProjection(DEFAULT_CAMERA, 1.5), [0, 0, 0, 1]));
    expect(centre[0]).toBeCloseTo(0, 6);
    expect(centre[1]).toBeCloseTo(0, 6);
    expect(centre[2]).toBeGreaterThan(-1);
    expect(centre[2]).toBeLessThan(1);
  });

  it('keeps the unit sphere inside the frame with a margin for displacement', () => {
    const m = viewProjection(DEFAULT_CAMERA, 1);
    for (let i = 0; i < 200; i++) {
      const t = (i / 200) * Math.PI * 2;
      for (const p of [
        [Math.cos(t), Math.sin(t), 0],
        [0, Math.cos(t), Math.sin(t)],
        [Math.cos(t), 0, Math.sin(t)],
      ]) {
        const [x, y] = ndc(transform(m, [p[0] * 1.2, p[1] * 1.2, p[2] * 1.2, 1]));
        expect(Math.abs(x)).toBeLessThan(1);
        expect(Math.abs(y)).toBeLessThan(1);
      }
    }
  });

  it('looks from +z towards -z at yaw 0, pitch 0 with +x to the right and +y up', () => {
    const m = viewProjection({ ...DEFAULT_CAMERA, yaw: 0, pitch: 0 }, 1);
    expect(ndc(transform(m, [0.5, 0, 0, 1]))[0]).toBeGreaterThan(0);
    expect(ndc(transform(m, [0, 0.5, 0, 1]))[1]).toBeGreaterThan(0);
    // Nearer points have smaller depth.
    expect(ndc(transform(m, [0, 0, 1, 1]))[2]).toBeLessThan(ndc(transform(m, [0, 0, -1, 1]))[2]);
  });
});

describe('tileTransform', () => {
  it('maps each pixel centre of the full image to the same pixel of its tile', () => {
    const W = 100;
    const H = 60;
    const tile = [30, 20, 25, 15] as const;
    const [sx, sy, ox, oy] = tileTransform(W, H, tile);
    for (const [px, py] of [
      [30, 20],
      [54, 34],
      [40, 27],
    ]) {
      const full = [((px + 0.5) / W) * 2 - 1, ((py + 0.5) / H) * 2 - 1];
      const inTile = [full[0] * sx + ox, full[1] * sy + oy];
      expect(((inTile[0] + 1) / 2) * tile[2] - 0.5).toBeCloseTo(px - tile[0], 9);
      expect(((inTile[1] + 1) / 2) * tile[3] - 0.5).toBeCloseTo(py - tile[1], 9);
    }
    expect(tileTransform(W, H, [0, 0, W, H])).toEqual([1, 1, 0, 0]);
  });
});
