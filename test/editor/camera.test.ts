import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  frameRect,
  MAX_ZOOM,
  MIN_ZOOM,
  panBy,
  screenToWorld,
  wheelZoomFactor,
  worldToScreen,
  zoomAt,
  type Camera,
} from '../../src/editor/camera';

const cam: Camera = { x: 100, y: -50, zoom: 2, width: 800, height: 600 };

describe('camera', () => {
  it('puts the camera centre at the viewport centre', () => {
    expect(worldToScreen(cam, { x: 100, y: -50 })).toEqual({ x: 400, y: 300 });
    // one world unit right of the centre is `zoom` pixels right
    expect(worldToScreen(cam, { x: 101, y: -50 })).toEqual({ x: 402, y: 300 });
  });

  it('screenToWorld inverts worldToScreen', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -1e4, max: 1e4, noNaN: true }),
        fc.double({ min: -1e4, max: 1e4, noNaN: true }),
        fc.double({ min: 0.1, max: 10, noNaN: true }),
        (x, y, zoom) => {
          const c = { ...cam, zoom };
          const back = screenToWorld(c, worldToScreen(c, { x, y }));
          expect(back.x).toBeCloseTo(x, 6);
          expect(back.y).toBeCloseTo(y, 6);
        },
      ),
    );
  });

  it('zooming keeps the world point under the cursor fixed', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 800, noNaN: true }),
        fc.double({ min: 0, max: 600, noNaN: true }),
        fc.double({ min: 0.5, max: 2, noNaN: true }),
        (sx, sy, f) => {
          const before = screenToWorld(cam, { x: sx, y: sy });
          const after = screenToWorld(zoomAt(cam, { x: sx, y: sy }, f), { x: sx, y: sy });
          expect(after.x).toBeCloseTo(before.x, 6);
          expect(after.y).toBeCloseTo(before.y, 6);
        },
      ),
    );
  });

  it('clamps the zoom to its limits', () => {
    expect(zoomAt(cam, { x: 0, y: 0 }, 1e6).zoom).toBe(MAX_ZOOM);
    expect(zoomAt(cam, { x: 0, y: 0 }, 1e-6).zoom).toBe(MIN_ZOOM);
  });

  it('wheel zoom in then out by the same delta returns to the same zoom', () => {
    const z = zoomAt(zoomAt(cam, { x: 10, y: 20 }, wheelZoomFactor(-100)), { x: 10, y: 20 }, wheelZoomFactor(100));
    expect(z.zoom).toBeCloseTo(cam.zoom, 10);
    expect(z.x).toBeCloseTo(cam.x, 8);
    expect(wheelZoomFactor(-100)).toBeGreaterThan(1); // wheel up zooms in
  });

  it('panning moves the world with the pointer', () => {
    const p = { x: 123, y: 456 };
    const w = screenToWorld(cam, p);
    const moved = panBy(cam, 30, -20);
    const s = worldToScreen(moved, w);
    expect(s.x).toBeCloseTo(p.x + 30, 9);
    expect(s.y).toBeCloseTo(p.y - 20, 9);
  });

  it('frames a rectangle inside the margins, centred', () => {
    const bounds = { x: 0, y: 0, w: 1000, h: 200 };
    const c = frameRect(cam, bounds, 50, 10);
    const tl = worldToScreen(c, { x: 0, y: 0 });
    const br = worldToScreen(c, { x: 1000, y: 200 });
    expect(tl.x).toBeCloseTo(50, 6); // width is the limiting side
    expect(br.x).toBeCloseTo(750, 6);
    expect((tl.y + br.y) / 2).toBeCloseTo(300, 6);
    expect(frameRect(cam, { x: 0, y: 0, w: 10, h: 10 }, 50, 1.5).zoom).toBe(1.5);
  });
});
