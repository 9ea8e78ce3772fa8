// The nested picture: group frames fit their inner graphs, the camera moves between graphs
// without the picture moving, zooming in by the wheel crosses into groups continuously at
// every depth, and the camera's numbers stay small however deep it is.
import { describe, expect, it } from 'vitest';
import type { Camera } from '../../src/editor/camera';
import { zoomAt } from '../../src/editor/camera';
import { Scene } from '../../src/editor/scopes/Scene';
import { apply, paddedBounds } from '../../src/editor/scopes/scopeTransform';
import { hitScene } from '../../src/editor/scopes/hitScene';
import { graphAtPath, validPrefix } from '../../src/editor/scopes/scopePath';
import { INTERACTIVE_ZOOM } from '../../src/editor/draw/drawScene';
import type { GraphDocument, GroupDefinition, NodeInstance } from '../../src/graph/types';

const node = (id: string, type: string, x = 0, y = 0, extra: Partial<NodeInstance> = {}): NodeInstance => ({
  id,
  type,
  position: [x, y],
  params: {},
  ...extra,
});

/** L1 contains L2 contains ... L<depth>; each level has a few library nodes and, but the last, one inner group node "g". */
function nested(depth: number): GraphDocument {
  const groups: Record<string, GroupDefinition> = {};
  for (let k = 1; k <= depth; k++) {
    const nodes = [
      node('in', 'group/input', -300, 0),
      node('a', 'math/add', 0, 0),
      node('b', 'noise/perlin3', 300, 200),
      node('out', 'group/output', 600, 0),
    ];
    if (k < depth) nodes.push(node('g', 'group', 250, -300, { group: `L${k + 1}` }));
    groups[`L${k}`] = {
      id: `L${k}`,
      name: `Level ${k}`,
      inputs: [{ name: 'x', type: 'float' }],
      outputs: [{ name: 'y', type: 'float' }],
      nodes,
      edges: [],
    };
  }
  return {
    format: 'texgraph/1',
    nodes: [
      node('pos', 'input/position', -400, 0),
      node('g', 'group', 0, 0, { group: 'L1' }),
      node('o', 'output/surface', 400, 0),
    ],
    edges: [],
    groups,
  };
}

const cam = (x: number, y: number, zoom: number, path?: string[]): Camera => ({
  x,
  y,
  zoom,
  width: 1000,
  height: 700,
  ...(path ? { path } : {}),
});

/** Where a root-graph point lands on screen through a camera (in whatever graph it is). */
function screenOf(scene: Scene, c: Camera, rootPoint: { x: number; y: number }): { x: number; y: number } {
  const t = scene.screenTransform(c, []);
  return { x: rootPoint.x * t.zoom + t.x, y: rootPoint.y * t.zoom + t.y };
}

describe('group frames', () => {
  it('a group node has a frame, and its inner graph (padded) fits inside it, centred', () => {
    const scene = new Scene(nested(2));
    const l = scene.layouts([]).get('g')!;
    expect(l.inner).toBeTruthy();
    const frame = scene.childFrame([], 'g')!;
    const bounds = scene.innerBounds('L1')!;
    const p = paddedBounds(bounds);
    const tl = apply(frame.transform, { x: p.x, y: p.y });
    const br = apply(frame.transform, { x: p.x + p.w, y: p.y + p.h });
    const box = frame.box;
    expect(tl.x).toBeGreaterThanOrEqual(box.x - 1e-9);
    expect(tl.y).toBeGreaterThanOrEqual(box.y - 1e-9);
    expect(br.x).toBeLessThanOrEqual(box.x + box.w + 1e-9);
    expect(br.y).toBeLessThanOrEqual(box.y + box.h + 1e-9);
    // fills one side exactly
    expect(Math.min(Math.abs(tl.x - box.x), Math.abs(tl.y - box.y))).toBeLessThan(1e-9);
    expect((tl.x + br.x) / 2).toBeCloseTo(box.x + box.w / 2, 9);
    // a node that is not a group has none
    expect(scene.childFrame([], 'pos')).toBeNull();
  });

  it('the frame of a group node follows its definition: a wider inner graph gives a flatter frame', () => {
    const d = nested(1);
    const wide: GraphDocument = {
      ...d,
      groups: { L1: { ...d.groups.L1, nodes: [...d.groups.L1.nodes, node('far', 'math/add', 3000, 0)] } },
    };
    const a = new Scene(d).layouts([]).get('g')!.inner!;
    const b = new Scene(wide).layouts([]).get('g')!.inner!;
    expect(b.h).toBeLessThan(a.h);
  });
});

describe('frames during a gesture', () => {
  it('hold still while an inner node is dragged outwards, and refit when the gesture ends', () => {
    const d = nested(1);
    const scene = new Scene(d);
    const before = scene.childFrame([], 'g')!.transform;
    scene.freeze(true);
    const moved: GraphDocument = {
      ...d,
      groups: {
        L1: {
          ...d.groups.L1,
          nodes: d.groups.L1.nodes.map((n) => (n.id === 'b' ? { ...n, position: [2500, 1800] as const } : n)),
        },
      },
    };
    scene.setDoc(moved);
    expect(scene.childFrame([], 'g')!.transform).toEqual(before);
    expect(scene.layouts(['g']).get('b')!.rect.x).toBe(2500);
    scene.freeze(false);
    const after = scene.childFrame([], 'g')!.transform;
    expect(after.s).toBeLessThan(before.s);
  });
});

describe('the camera across graphs', () => {
  it('converting a camera into a group and back changes neither it nor the picture', () => {
    const scene = new Scene(nested(3));
    const c = cam(10, 20, 2);
    const inner = scene.convert(c, ['g', 'g']);
    expect(inner.path).toEqual(['g', 'g']);
    const back = scene.convert(inner, []);
    expect(back.x).toBeCloseTo(c.x, 9);
    expect(back.y).toBeCloseTo(c.y, 9);
    expect(back.zoom).toBeCloseTo(c.zoom, 9);
    for (const p of [
      { x: 0, y: 0 },
      { x: 123, y: -45 },
    ]) {
      const a = screenOf(scene, c, p),
        b = screenOf(scene, inner, p);
      expect(b.x).toBeCloseTo(a.x, 6);
      expect(b.y).toBeCloseTo(a.y, 6);
    }
  });

  it('normalize puts the camera in the group whose frame fills the view, without moving the picture', () => {
    const scene = new Scene(nested(2));
    const box = scene.childFrame([], 'g')!.box;
    const c = cam(box.x + box.w / 2, box.y + box.h / 2, (1000 * 0.9) / box.w);
    const n = scene.normalize(c);
    expect(n.path).toEqual(['g']);
    const probe = { x: box.x + 10, y: box.y + 7 };
    expect(screenOf(scene, n, probe).x).toBeCloseTo(screenOf(scene, c, probe).x, 6);
    // looking at the group from further away: the root graph
    expect(scene.normalize(cam(box.x, box.y, 1)).path ?? []).toEqual([]);
    // and out again when the camera leaves the frame
    expect(scene.normalize({ ...n, x: n.x + 1e6 }).path ?? []).toEqual([]);
  });

  it('zooming in with the wheel crosses into nested groups continuously, five deep, with small numbers', () => {
    const depth = 5;
    const scene = new Scene(nested(depth));
    // aim at the deepest group's first node, as a user wheeling in on it
    const inner = ['g', 'g', 'g', 'g', 'g'];
    const target = scene.layouts(inner).get('a')!.rect;
    let c = scene.normalize(cam(0, 0, 0.5));
    const rootTarget = () => {
      const t = scene.toRoot(inner)!;
      return apply(t, { x: target.x + target.w / 2, y: target.y + target.h / 2 });
    };
    let maxZoom = 0;
    let maxCoord = 0;
    for (let step = 0; step < 400 && (c.path ?? []).length < depth; step++) {
      const s = screenOf(scene, c, rootTarget());
      const next = scene.normalize(zoomAt(c, s, 1.3));
      // the point under the cursor stays under the cursor (no jump at a crossing)
      const after = screenOf(scene, next, rootTarget());
      expect(after.x).toBeCloseTo(s.x, 3);
      expect(after.y).toBeCloseTo(s.y, 3);
      c = next;
      maxZoom = Math.max(maxZoom, c.zoom);
      maxCoord = Math.max(maxCoord, Math.abs(c.x), Math.abs(c.y));
    }
    expect(c.path).toEqual(inner);
    expect(maxZoom).toBeLessThan(17);
    expect(maxCoord).toBeLessThan(1e4);
    // the deepest graph's own zoom, and the root's would have been thousands of times larger
    expect(scene.convert(c, []).zoom / c.zoom).toBeGreaterThan(1000);
  });

  it('a path whose group node is gone is cut back', () => {
    const d = nested(2);
    const scene = new Scene(d);
    const inside = scene.normalize(scene.convert(cam(0, 0, 1), ['g', 'g']));
    const without: GraphDocument = {
      ...d,
      groups: { ...d.groups, L1: { ...d.groups.L1, nodes: d.groups.L1.nodes.filter((n) => n.id !== 'g') } },
    };
    scene.setDoc(without);
    expect(validPrefix(without, ['g', 'g'])).toEqual(['g']);
    expect(graphAtPath(without, ['g', 'g'])).toBeNull();
    const cut = scene.normalize(inside);
    expect((cut.path ?? []).length).toBeLessThan(2);
  });

  it('framing a group fits its nodes in the view, in its own units', () => {
    const scene = new Scene(nested(2));
    const f = scene.framing(['g'], cam(0, 0, 1), 40, 1.2);
    expect(f.path).toEqual(['g']);
    const layouts = [...scene.layouts(['g']).values()];
    for (const l of layouts) {
      expect((l.rect.x - f.x) * f.zoom + 500).toBeGreaterThanOrEqual(39);
      expect((l.rect.x + l.rect.w - f.x) * f.zoom + 500).toBeLessThanOrEqual(961);
    }
  });
});

describe('hitScene', () => {
  const graphs = (d: GraphDocument) => ({
    order: (p: readonly string[]) => graphAtPath(d, p)?.nodes.map((n) => n.id) ?? [],
    edges: (p: readonly string[]) => graphAtPath(d, p)?.edges ?? [],
  });

  it('a press on a small frame is a press on the group node; zoomed in, it is inside the group', () => {
    const d = nested(2);
    const scene = new Scene(d);
    const frame = scene.childFrame([], 'g')!;
    const inner = scene.layouts(['g']).get('a')!.rect;
    const point = apply(frame.transform, { x: inner.x + inner.w / 2, y: inner.y + inner.h / 2 });
    // small: the group node
    const far = cam(point.x, point.y, 0.6);
    expect(frame.transform.s * far.zoom).toBeLessThan(INTERACTIVE_ZOOM);
    const small = hitScene(scene, far, { x: 500, y: 350 }, graphs(d));
    expect(small.path).toEqual([]);
    expect('node' in small.hit && small.hit.node).toBe('g');
    // big: the inner node, with the point in the inner graph's units
    const near = cam(point.x, point.y, (INTERACTIVE_ZOOM * 2) / frame.transform.s);
    const big = hitScene(scene, near, { x: 500, y: 350 }, graphs(d));
    expect(big.path).toEqual(['g']);
    expect('node' in big.hit && big.hit.node).toBe('a');
    expect(big.world.x).toBeCloseTo(inner.x + inner.w / 2, 6);
    // empty canvas inside the frame is the group's canvas
    const box = frame.box;
    const corner = cam(box.x + 2, box.y + 2, (INTERACTIVE_ZOOM * 2) / frame.transform.s);
    const empty = hitScene(scene, corner, { x: 500, y: 350 }, graphs(d));
    expect(empty.path).toEqual(['g']);
    expect(empty.hit.kind).toBe('empty');
  });
});
