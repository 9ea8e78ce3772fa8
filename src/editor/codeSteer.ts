/**
 * Zooming into a node reveals its code (the design document's promise): a wheel zoom around
 * the cursor alone ends on a screen-filling preview with the code below the window. Once a
 * zoom-in makes the code under the cursor readable, each further notch also eases the view
 * a share of the way toward the code box, so a few notches in land on the code.
 */
import { panBy, worldToScreen, type Camera } from './camera';
import type { SceneHit } from './scopes/hitScene';
import type { Scene } from './scopes/Scene';
import { CODE_TEXT_PX } from './semanticZoom';

/** The share of the way to the code each notch moves the view. */
const EASE = 0.35;

/** `c` (just zoomed in over `hit`) moved toward the code box of the node under the cursor, once its code reads. */
export function steerTowardCode(c: Camera, hit: SceneHit, scene: Scene): Camera {
  if (!('node' in hit.hit) || !hit.hit.node) return c;
  const l = scene.layouts(hit.path).get(hit.hit.node);
  if (!l?.code) return c;
  const local = scene.convert(c, hit.path);
  if (l.code.font * local.zoom < CODE_TEXT_PX) return c;
  const r = l.code.rect;
  // the code's centre, or a point near its top when it is taller than the window
  const target = worldToScreen(local, {
    x: r.x + r.w / 2,
    y: r.y + Math.min(r.h / 2, local.height / local.zoom / 2 - 10),
  });
  return panBy(c, (c.width / 2 - target.x) * EASE, (c.height / 2 - target.y) * EASE);
}
