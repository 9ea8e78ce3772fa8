/** Wheel heuristics: mouse notches zoom, trackpad scrolls pan, pinches (ctrl+wheel) zoom by the pinch's own scale. */
import { describe, expect, it } from 'vitest';
import { WheelClassifier, WHEEL_BURST_MS, wheelDevice, type WheelSample } from '../../src/editor/wheelGesture';
import { screenToWorld, zoomAt, type Camera } from '../../src/editor/camera';

const ev = (over: Partial<WheelSample>): WheelSample => ({
  deltaX: 0,
  deltaY: 0,
  deltaMode: 0,
  ctrlKey: false,
  timeStamp: 0,
  ...over,
});

describe('wheel device', () => {
  it('reads line and page units and whole legacy notches as a mouse', () => {
    expect(wheelDevice(ev({ deltaY: 3, deltaMode: 1 }))).toBe('mouse'); // Firefox notch
    expect(wheelDevice(ev({ deltaY: 100, wheelDeltaY: -120 }))).toBe('mouse'); // Chromium on Windows
    expect(wheelDevice(ev({ deltaY: 53, wheelDeltaY: -120 }))).toBe('mouse');
    expect(wheelDevice(ev({ deltaY: -120 }))).toBe('mouse'); // no legacy field: a big whole step
  });

  it('reads fractional, two-axis or legacy = -3 delta events as a trackpad', () => {
    expect(wheelDevice(ev({ deltaY: 2.5 }))).toBe('trackpad');
    expect(wheelDevice(ev({ deltaX: 4, deltaY: -7 }))).toBe('trackpad');
    expect(wheelDevice(ev({ deltaY: 12, wheelDeltaY: -36 }))).toBe('trackpad'); // Safari / Chromium on macOS
  });

  it('does not decide on a small whole vertical step alone', () => {
    expect(wheelDevice(ev({ deltaY: 4 }))).toBeNull();
  });
});

describe('wheel gestures', () => {
  it('a pinch (ctrl+wheel, deltaY = -100 ln scale) zooms by exactly the pinch scale', () => {
    const w = new WheelClassifier();
    let zoom = 1;
    // a pinch opening to 1.8x in 30 events, as Chromium's touchpad pinch queue sends it
    const step = Math.pow(1.8, 1 / 30);
    for (let i = 0; i < 30; i++) {
      const g = w.classify(ev({ ctrlKey: true, deltaY: -100 * Math.log(step), timeStamp: i * 16 }));
      expect(g.kind).toBe('zoom');
      if (g.kind === 'zoom') zoom *= g.factor;
    }
    expect(zoom).toBeCloseTo(1.8, 6);
  });

  it('ctrl + a mouse notch zooms, but by a bounded step rather than e^-1', () => {
    const g = new WheelClassifier().classify(ev({ ctrlKey: true, deltaY: 100, wheelDeltaY: -120 }));
    expect(g.kind).toBe('zoom');
    if (g.kind !== 'zoom') return;
    expect(g.factor).toBeLessThan(1);
    expect(g.factor).toBeGreaterThan(0.7);
  });

  it('a mouse notch zooms around the cursor: in and out again returns to the start', () => {
    const w = new WheelClassifier();
    const a = w.classify(ev({ deltaY: -100, wheelDeltaY: 120, timeStamp: 0 }));
    const b = w.classify(ev({ deltaY: 100, wheelDeltaY: -120, timeStamp: 1000 }));
    expect(a.kind).toBe('zoom');
    expect(b.kind).toBe('zoom');
    if (a.kind === 'zoom' && b.kind === 'zoom') {
      expect(a.factor).toBeGreaterThan(1);
      expect(a.factor * b.factor).toBeCloseTo(1, 12);
    }
  });

  it('a two-finger scroll pans both axes, following the fingers', () => {
    const g = new WheelClassifier().classify(ev({ deltaX: 6.5, deltaY: -3.25 }));
    expect(g).toEqual({ kind: 'pan', dx: -6.5, dy: 3.25 });
  });

  it('a trackpad burst stays a pan when its later events look like small whole notches', () => {
    const w = new WheelClassifier();
    expect(w.classify(ev({ deltaY: 1.5, timeStamp: 0 })).kind).toBe('pan');
    // a slow vertical scroll: whole pixels, some big enough to pass for a wheel
    for (const [i, dy] of [4, 12, 60, 8].entries())
      expect(w.classify(ev({ deltaY: dy, timeStamp: 16 * (i + 1) })).kind).toBe('pan');
  });

  it('a new burst decides afresh: a mouse notch after a trackpad pause zooms', () => {
    const w = new WheelClassifier();
    expect(w.classify(ev({ deltaY: 1.5, timeStamp: 0 })).kind).toBe('pan');
    expect(w.classify(ev({ deltaY: 100, wheelDeltaY: -120, timeStamp: WHEEL_BURST_MS + 50 })).kind).toBe('zoom');
  });

  it('a mouse burst keeps zooming; shift+wheel (sideways) pans', () => {
    const w = new WheelClassifier();
    expect(w.classify(ev({ deltaY: 100, wheelDeltaY: -120, timeStamp: 0 })).kind).toBe('zoom');
    expect(w.classify(ev({ deltaY: 4, timeStamp: 30 })).kind).toBe('zoom');
    expect(new WheelClassifier().classify(ev({ deltaX: 100, shiftKey: true, timeStamp: 0 }))).toEqual({
      kind: 'pan',
      dx: -100,
      dy: 0,
    });
  });

  it('line-mode deltas are scaled to pixels', () => {
    const g = new WheelClassifier().classify(ev({ deltaY: -3, deltaMode: 1 }));
    expect(g.kind).toBe('zoom');
    if (g.kind === 'zoom') expect(g.factor).toBeCloseTo(Math.exp(48 * 0.0022), 9);
  });

  it('a pinch zoom keeps the world point under the cursor fixed', () => {
    const cam: Camera = { x: 30, y: 40, zoom: 0.7, width: 900, height: 600 };
    const at = { x: 610, y: 140 };
    const g = new WheelClassifier().classify(ev({ ctrlKey: true, deltaY: -8 }));
    if (g.kind !== 'zoom') throw new Error('not a zoom');
    const after = zoomAt(cam, at, g.factor);
    expect(after.zoom).toBeCloseTo(0.7 * Math.exp(0.08), 9);
    const p0 = screenToWorld(cam, at),
      p1 = screenToWorld(after, at);
    expect(p1.x).toBeCloseTo(p0.x, 9);
    expect(p1.y).toBeCloseTo(p0.y, 9);
  });
});
