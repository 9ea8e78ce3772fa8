/**
 * Pointer input of the main preview's canvas: on a solid, drag orbits the camera and the
 * wheel zooms; in the 2D view, drag pans and the wheel zooms about the cursor; a
 * double-click resets the view. The preview itself (src/render) only takes the camera and
 * the slice it is given.
 */
import type { MainPreview } from '../render/preview/MainPreview';

/** Listens to `canvas` and drives `main`; returns the function that stops listening. */
export function attachMainPreviewInput(canvas: HTMLCanvasElement, main: MainPreview): () => void {
  let drag: { x: number; y: number; id: number } | null = null;
  const down = (e: PointerEvent) => {
    if (e.button !== 0) return;
    drag = { x: e.clientX, y: e.clientY, id: e.pointerId };
    canvas.setPointerCapture?.(e.pointerId);
  };
  const move = (e: PointerEvent) => {
    if (!drag || e.pointerId !== drag.id) return;
    const dx = e.clientX - drag.x;
    const dy = e.clientY - drag.y;
    drag = { ...drag, x: e.clientX, y: e.clientY };
    if (main.shape === '2d') {
      const [x, y, w, h] = main.slice;
      const scale = h / Math.max(1, canvas.clientHeight || canvas.height);
      main.setSlice([x - dx * scale, y + dy * scale, w, h]);
    } else {
      const c = main.camera;
      main.setCamera({ ...c, yaw: c.yaw - dx * 0.01, pitch: c.pitch + dy * 0.01 });
    }
  };
  const up = (e: PointerEvent) => {
    if (drag && e.pointerId === drag.id) drag = null;
  };
  const wheel = (e: WheelEvent) => {
    e.preventDefault();
    const factor = Math.exp(e.deltaY * 0.0015);
    if (main.shape === '2d') {
      // Zoom about the cursor: the texture point under it stays put.
      const rect = canvas.getBoundingClientRect();
      const fx = rect.width ? (e.clientX - rect.left) / rect.width : 0.5;
      const fy = rect.height ? 1 - (e.clientY - rect.top) / rect.height : 0.5;
      const [x, y, w, h] = main.slice;
      main.setSlice([x + fx * w * (1 - factor), y + fy * h * (1 - factor), w * factor, h * factor]);
    } else {
      main.setCamera({ ...main.camera, distance: main.camera.distance * factor });
    }
  };
  const reset = () => main.resetView();
  canvas.addEventListener('pointerdown', down);
  canvas.addEventListener('pointermove', move);
  canvas.addEventListener('pointerup', up);
  canvas.addEventListener('pointercancel', up);
  canvas.addEventListener('wheel', wheel, { passive: false });
  canvas.addEventListener('dblclick', reset);
  return () => {
    canvas.removeEventListener('pointerdown', down);
    canvas.removeEventListener('pointermove', move);
    canvas.removeEventListener('pointerup', up);
    canvas.removeEventListener('pointercancel', up);
    canvas.removeEventListener('wheel', wheel);
    canvas.removeEventListener('dblclick', reset);
  };
}
