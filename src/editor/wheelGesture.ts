/**
 * What a wheel event means on the graph canvas. Browsers send one event type for three
 * gestures:
 * - a mouse wheel notch: zoom around the cursor (Blender's node editor);
 * - a trackpad's two-finger scroll: pan, in both axes, following the fingers;
 * - a trackpad pinch, which Chromium, Firefox and Safari send as a wheel event with
 *   ctrlKey set and deltaY = -100 ln(scale) (Chromium's touchpad pinch queue): zoom by
 *   exactly the pinch's scale, so the graph stays under the fingers. Ctrl + a mouse wheel
 *   arrives the same way and zooms too, capped per event so a notch is not a jump.
 * A mouse and a trackpad are told apart from the event (line or page units, whole notches
 * in the legacy wheelDelta, fractional or two-axis pixel deltas), and a burst of events
 * keeps the kind its first clear event had: a trackpad's slow vertical scroll sends small
 * whole-pixel deltas that look like a free-spinning wheel mid-gesture.
 */
import { wheelZoomFactor } from './camera';
import { clamp } from './geometry';

/** The fields of a WheelEvent the classifier reads (tests build them by hand). */
export interface WheelSample {
  readonly deltaX: number;
  readonly deltaY: number;
  /** 0 pixels, 1 lines, 2 pages. */
  readonly deltaMode: number;
  readonly ctrlKey: boolean;
  readonly shiftKey?: boolean;
  /** The legacy (non-standard) wheelDeltaY that Chromium and Safari still send: 120 per notch. */
  readonly wheelDeltaY?: number;
  /** Milliseconds. */
  readonly timeStamp: number;
}

/** A camera move: pan by a screen delta (px), or zoom by a factor around the cursor. */
export type WheelGesture =
  | { readonly kind: 'pan'; readonly dx: number; readonly dy: number }
  | { readonly kind: 'zoom'; readonly factor: number };

/** Events closer than this (ms) belong to one burst (one gesture). */
export const WHEEL_BURST_MS = 220;
/** Pixels one line / one page of a line- or page-mode event stands for. */
const LINE_PX = 16;
const PAGE_PX = 400;
/** A ctrl+wheel event zooms by at most this factor (a pinch sends many small ones). */
const MAX_PINCH_STEP = Math.exp(0.25);

/** The pointing device a wheel event most likely came from; null when the event alone does not say. */
export function wheelDevice(e: WheelSample): 'mouse' | 'trackpad' | null {
  if (e.deltaMode !== 0) return 'mouse'; // Firefox reports wheel notches in lines
  const legacy = e.wheelDeltaY;
  if (legacy !== undefined && legacy !== 0 && Math.abs(legacy) % 120 === 0 && e.deltaX === 0) return 'mouse';
  if (!Number.isInteger(e.deltaY) || !Number.isInteger(e.deltaX)) return 'trackpad';
  // two axes at once is a hand on a pad (a shifted mouse wheel scrolls x only)
  if (e.deltaX !== 0 && e.deltaY !== 0) return 'trackpad';
  if (legacy !== undefined && legacy !== 0 && legacy === -3 * e.deltaY) return 'trackpad';
  if (Math.abs(e.deltaY) >= 50 || Math.abs(e.deltaX) >= 50) return 'mouse';
  return null;
}

/** Classifies wheel events into pans and zooms, remembering the device within a burst. */
export class WheelClassifier {
  private burstDevice: 'mouse' | 'trackpad' | null = null;
  private last = Number.NEGATIVE_INFINITY;

  /** The camera move for one event. */
  classify(e: WheelSample): WheelGesture {
    const scale = e.deltaMode === 1 ? LINE_PX : e.deltaMode === 2 ? PAGE_PX : 1;
    const dx = e.deltaX * scale;
    const dy = e.deltaY * scale;
    if (e.timeStamp - this.last > WHEEL_BURST_MS) this.burstDevice = null;
    this.last = e.timeStamp;
    if (e.ctrlKey) return { kind: 'zoom', factor: clamp(Math.exp(-dy / 100), 1 / MAX_PINCH_STEP, MAX_PINCH_STEP) };
    const device = this.burstDevice ?? wheelDevice(e);
    this.burstDevice = device;
    // unknown small whole-pixel deltas: a pad (a wheel notch is tens of pixels)
    if (device !== 'mouse') return { kind: 'pan', dx: -dx, dy: -dy };
    // a mouse: shift+wheel (and tilt wheels) scroll sideways, which pans; the wheel zooms
    if (dy === 0 && dx !== 0) return { kind: 'pan', dx: -dx, dy: 0 };
    return { kind: 'zoom', factor: wheelZoomFactor(dy) };
  }
}
