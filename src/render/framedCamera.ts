/**
 * The default camera distance for a solid: the nearest orbit distance at which every
 * point of the shape, grown by a margin for displacement, projects inside the image.
 * Found by bisection on the projected extent (which shrinks as the camera backs away),
 * for the camera's own angles and the image's aspect, so a cube's corners are never cut.
 */
import type { SurfaceMesh } from '../mesh/surfaceMesh';
import { meshFrame } from '../mesh/textureSpace';
import { DEFAULT_CAMERA, viewProjection, type OrbitCamera } from './OrbitCamera';
import { transform } from './mat4';
import { shapeMesh, type Shape } from './shapes/shapeMesh';

/** How far displacement may push the surface out (as a factor of the shape's size) and still show whole. */
export const FRAMING_MARGIN = 1.25;
/** The largest |x| or |y| (normalised device coordinates) the grown shape may reach: a few pixels clear of the edge. */
const FILL = 0.95;

/** Distinct vertex positions of a shape's mesh (the solid meshes hold their silhouettes' points). */
const outlines = new Map<Shape, Float32Array>();
function outline(shape: Shape): Float32Array {
  let points = outlines.get(shape);
  if (!points) outlines.set(shape, (points = shapeMesh(shape).positions));
  return points;
}

/** The largest |x| or |y| in normalised device coordinates of the points, or Infinity when one is behind the camera. */
function extent(p: Float32Array, camera: OrbitCamera, aspect: number): number {
  const m = viewProjection(camera, aspect);
  let most = 0;
  for (let i = 0; i < p.length; i += 3) {
    const [x, y, , w] = transform(m, [p[i] * FRAMING_MARGIN, p[i + 1] * FRAMING_MARGIN, p[i + 2] * FRAMING_MARGIN, 1]);
    if (w <= 0) return Infinity;
    most = Math.max(most, Math.abs(x / w), Math.abs(y / w));
  }
  return most;
}

const cache = new Map<string, number>();

/** The nearest distance along the camera's view line at which `points` fill at most FILL of the image. */
function frameDistance(points: Float32Array, aspect: number, camera: OrbitCamera): number {
  let near = 1;
  let far = 64;
  for (let i = 0; i < 40; i++) {
    const mid = (near + far) / 2;
    if (extent(points, { ...camera, distance: mid }, aspect) <= FILL) far = mid;
    else near = mid;
  }
  return far;
}

/** `camera` (DEFAULT_CAMERA's angles by default) moved along its view line to frame `shape` fully in a width/height = aspect image. */
export function framedCamera(shape: Shape, aspect = 1, camera: OrbitCamera = DEFAULT_CAMERA): OrbitCamera {
  const key = `${shape}:${aspect}:${camera.yaw}:${camera.pitch}:${camera.fovY}`;
  let distance = cache.get(key);
  if (distance === undefined) {
    distance = frameDistance(outline(shape), aspect, camera);
    if (cache.size > 64) cache.clear();
    cache.set(key, distance);
  }
  return { ...camera, distance };
}

/** At most this many of a mesh's points are projected to frame it (with its extremes, so nothing sticking out is cut). */
const MESH_OUTLINE_POINTS = 20_000;
const meshOutlines = new WeakMap<SurfaceMesh, Float32Array>();

/** A user's mesh's points in the framed space (meshFrame): every one when few, else a spread and the extremes. */
function meshOutline(mesh: SurfaceMesh): Float32Array {
  let points = meshOutlines.get(mesh);
  if (points) return points;
  const p = mesh.positions;
  const count = p.length / 3;
  const stride = Math.max(1, Math.ceil(count / MESH_OUTLINE_POINTS));
  const chosen: number[] = [];
  for (let v = 0; v < count; v += stride) chosen.push(v);
  if (stride > 1)
    for (let c = 0; c < 3; c++) {
      let lo = 0;
      let hi = 0;
      for (let v = 1; v < count; v++) {
        if (p[v * 3 + c] < p[lo * 3 + c]) lo = v;
        if (p[v * 3 + c] > p[hi * 3 + c]) hi = v;
      }
      chosen.push(lo, hi);
    }
  const m = meshFrame(mesh.bounds);
  points = new Float32Array(chosen.length * 3);
  chosen.forEach((v, i) => {
    for (let r = 0; r < 3; r++)
      points![i * 3 + r] = m[r] * p[v * 3] + m[4 + r] * p[v * 3 + 1] + m[8 + r] * p[v * 3 + 2] + m[12 + r];
  });
  meshOutlines.set(mesh, points);
  return points;
}

/** `camera` moved along its view line to frame a user's mesh (drawn at meshFrame) as framedCamera frames a shape. */
export function framedMeshCamera(mesh: SurfaceMesh, aspect = 1, camera: OrbitCamera = DEFAULT_CAMERA): OrbitCamera {
  return { ...camera, distance: frameDistance(meshOutline(mesh), aspect, camera) };
}
