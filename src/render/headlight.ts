/**
 * The one headlight of every lit view (the main preview, node previews' spheres, headless
 * renders, the material shading): a light above and to the left of the camera, so the lit
 * side faces the viewer. Colour graphs take it in shaders/shading/tg_headlight.glsl,
 * materials in tg_pbr_shade.glsl.
 */
import { cameraEye, type OrbitCamera } from './OrbitCamera';

/** The light's direction in object space (unit vector towards the light) for `camera`. */
export function headlight(camera: OrbitCamera): [number, number, number] {
  const eye = cameraEye(camera);
  const d = Math.hypot(eye[0], eye[1], eye[2]) || 1;
  const f = [eye[0] / d, eye[1] / d, eye[2] / d];
  // right = normalize(cross(up, f)) with up = +y; then up' = cross(f, right).
  const rl = Math.hypot(f[2], f[0]) || 1;
  const r = [f[2] / rl, 0, -f[0] / rl];
  const u = [f[1] * r[2] - f[2] * r[1], f[2] * r[0] - f[0] * r[2], f[0] * r[1] - f[1] * r[0]];
  const l = [f[0] - 0.45 * r[0] + 0.6 * u[0], f[1] - 0.45 * r[1] + 0.6 * u[1], f[2] - 0.45 * r[2] + 0.6 * u[2]];
  const n = Math.hypot(l[0], l[1], l[2]);
  return [l[0] / n, l[1] / n, l[2] / n];
}

/** The camera that sees the 2D view's plane straight on (from +z). */
export const PLANE_CAMERA: OrbitCamera = { yaw: 0, pitch: 0, distance: 1, fovY: Math.PI / 4 };
