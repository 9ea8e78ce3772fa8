/**
 * What is under a screen point of the nested canvas: the hit in the deepest graph whose
 * nodes are big enough there to be worked on. A press on a group's frame while its inner
 * graph is small is a press on the group node; once the inner nodes are big enough it is
 * a press inside the group (on an inner node, socket, widget, wire, or its empty canvas).
 */
import type { Edge } from '../../graph/types';
import type { Camera } from '../camera';
import { contains, type Point } from '../geometry';
import { hitTest, type Hit } from '../hitTest';
import { INTERACTIVE_ZOOM } from '../draw/drawScene';
import type { Scene, ScreenTransform } from './Scene';
import type { ScopePath } from './scopePath';

/** A hit, the graph it is in, the point in that graph's units, and that graph's screen transform. */
export interface SceneHit {
  readonly path: ScopePath;
  readonly hit: Hit;
  readonly world: Point;
  readonly transform: ScreenTransform;
}

/** What the hit test reads of each graph: its draw order and its edges. */
export interface SceneGraphs {
  order(path: ScopePath): readonly string[];
  edges(path: ScopePath): readonly Edge[];
}

/** Hit-tests a screen point through the nesting (see the file comment). */
export function hitScene(scene: Scene, cam: Camera, screen: Point, graphs: SceneGraphs): SceneHit {
  let path = scene.drawRoot(cam);
  let t = scene.screenTransform(cam, path);
  for (let depth = 0; depth < 64; depth++) {
    const world = { x: (screen.x - t.x) / t.zoom, y: (screen.y - t.y) / t.zoom };
    const layouts = scene.layouts(path);
    const hit = hitTest(layouts, graphs.order(path), graphs.edges(path), world, t.zoom);
    const l = hit.kind === 'node' || hit.kind === 'preview' ? layouts.get(hit.node) : undefined;
    const frame = l?.inner && contains(l.inner, world) ? scene.childFrame(path, l.node.id) : null;
    if (!frame || t.zoom * frame.transform.s < INTERACTIVE_ZOOM) return { path, hit, world, transform: t };
    path = [...path, (l as NonNullable<typeof l>).node.id];
    t = { zoom: t.zoom * frame.transform.s, x: t.x + frame.transform.x * t.zoom, y: t.y + frame.transform.y * t.zoom };
  }
  return { path, hit: { kind: 'empty' }, world: screen, transform: t };
}
