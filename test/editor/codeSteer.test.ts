// Wheeling in over a node ends on its code: the view eases toward the code box once the code reads.
import { describe, expect, it } from 'vitest';
import { visibleWorld, zoomAt, type Camera } from '../../src/editor/camera';
import { steerTowardCode } from '../../src/editor/codeSteer';
import { hitScene } from '../../src/editor/scopes/hitScene';
import { graphAtPath } from '../../src/editor/scopes/scopePath';
import { Scene } from '../../src/editor/scopes/Scene';
import type { GraphDocument } from '../../src/graph/types';

const doc: GraphDocument = {
  format: 'texgraph/1',
  nodes: [{ id: 'n', type: 'noise/perlin3', position: [0, 0], params: {} }],
  edges: [],
  groups: {},
};
const graphs = {
  order: (p: readonly string[]) => graphAtPath(doc, p)?.nodes.map((n) => n.id) ?? [],
  edges: (p: readonly string[]) => graphAtPath(doc, p)?.edges ?? [],
};

/** Wheel notches in at the screen point over the node's preview centre, as a user does; the last camera. */
function wheelIn(steer: boolean, notches: number): { cam: Camera; scene: Scene } {
  const scene = new Scene(doc);
  const l = scene.layouts([]).get('n')!;
  const p = l.preview!;
  let cam: Camera = { x: p.x + p.w / 2, y: p.y + p.h / 2, zoom: 0.5, width: 900, height: 520 };
  const at = { x: 450, y: 260 };
  for (let i = 0; i < notches; i++) {
    const next = zoomAt(cam, at, 1.3);
    cam = steer ? steerTowardCode(next, hitScene(scene, cam, at, graphs), scene) : next;
  }
  return { cam, scene };
}

const codeInView = (cam: Camera, scene: Scene) => {
  const r = scene.layouts([]).get('n')!.code!.rect;
  const v = visibleWorld(cam);
  return r.y < v.y + v.h && r.y + r.h > v.y && r.x < v.x + v.w && r.x + r.w > v.x;
};

describe('zooming into a node reveals its code', () => {
  it('a plain zoom around the cursor ends on the preview, the code off screen (what the steer fixes)', () => {
    const { cam, scene } = wheelIn(false, 14);
    expect(codeInView(cam, scene)).toBe(false);
  });

  it('with the steer the same notches end with the code in view', () => {
    const { cam, scene } = wheelIn(true, 14);
    expect(codeInView(cam, scene)).toBe(true);
  });

  it('does not move the view before the code is readable', () => {
    const scene = new Scene(doc);
    const cam: Camera = { x: 0, y: 0, zoom: 0.3, width: 900, height: 520 };
    const at = { x: 450, y: 260 };
    const next = zoomAt(cam, at, 1.3);
    expect(steerTowardCode(next, hitScene(scene, cam, at, graphs), scene)).toEqual(next);
  });
});
