/** The 3D preview camera: orbits the origin, where every preview shape sits. */
import { lookAt, multiply, perspective, type Mat4 } from './mat4';

/** Where the camera is: angles in radians, distance from the origin in object units. */
export interface OrbitCamera {
  /** Rotation about +y; 0 looks down -z from +z. */
  readonly yaw: number;
  /** Elevation above the xz plane, clamped just short of the poles. */
  readonly pitch: number;
  readonly distance: number;
  /** Vertical field of view. */
  readonly fovY: number;
}

/** A three-quarter view that shows the unit shapes (radius or half-size 1) whole, with room for displacement. */
export const DEFAULT_CAMERA: OrbitCamera = {
  yaw: (35 * Math.PI) / 180,
  pitch: (25 * Math.PI) / 180,
  distance: 3.6,
  fovY: (40 * Math.PI) / 180,
};

/** The eye position of an orbit camera. */
export function cameraEye(camera: OrbitCamera): [number, number, number] {
  const pitch = Math.max(-1.55, Math.min(1.55, camera.pitch));
  const c = Math.cos(pitch);
  return [
    camera.distance * c * Math.sin(camera.yaw),
    camera.distance * Math.sin(pitch),
    camera.distance * c * Math.cos(camera.yaw),
  ];
}

/** Projection * view for an image of the given aspect ratio (width / height). */
export function viewProjection(camera: OrbitCamera, aspect: number): Mat4 {
  const near = Math.max(0.01, camera.distance - 3);
  const far = camera.distance + 3;
  const view = lookAt(cameraEye(camera), [0, 0, 0], [0, 1, 0]);
  return multiply(perspective(camera.fovY, aspect, near, far), view);
}
