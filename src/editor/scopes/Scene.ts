/**
 * The nested picture the editor shows: every graph laid out in its own units, each group
 * node's inner graph fitted into the node's frame, and the camera expressed in the units
 * of one of them (its path). Moving the camera between graphs is a change of units, not of
 * picture, so zooming into a group is continuous at every depth; keeping the camera in the
 * deepest graph that fills the view keeps numbers (and Canvas2D's float32 transforms) small.
 */
import type { GraphDocument, Scope } from '../../graph/types';
import { GROUP_TYPE } from '../../graph/types';
import type { Camera } from '../camera';
import { clamp, contains, union, type Point, type Rect } from '../geometry';
import { layoutGraph, type NodeLayout } from '../layout';
import { applyRect, compose, fitTransform, IDENTITY, type ScopeTransform } from './scopeTransform';
import { graphAtPath, ROOT_PATH, samePath, type ScopePath } from './scopePath';

/** Screen px = world * zoom + (x, y), for the graph at one path. */
export interface ScreenTransform {
  readonly zoom: number;
  readonly x: number;
  readonly y: number;
}

/** A group node's frame in the units of the graph it sits in, and how its inner graph maps into it. */
export interface ChildFrame {
  readonly box: Rect;
  /** Inner units -> the outer graph's units. */
  readonly transform: ScopeTransform;
}

/** The camera is in a group while the group's frame holds the view's centre and fills this much of the view (per axis, either). */
const INSIDE_FILL = 0.6;

interface CachedLayouts {
  readonly epoch: number;
  readonly nodes: unknown;
  readonly edges: unknown;
  readonly groups: unknown;
  readonly layouts: Map<string, NodeLayout>;
}

/** Layouts and frames of a document's graphs, and camera arithmetic across them. */
export class Scene {
  private current: GraphDocument;
  private readonly cache = new Map<string, CachedLayouts>();
  private readonly boundsCache = new Map<
    string,
    { readonly layouts: Map<string, NodeLayout>; readonly bounds: Rect | null }
  >();
  private readonly visiting = new Set<string>();
  /** Inner extents kept while a gesture runs (see freeze). */
  private frozen: Map<string, Rect | null> | null = null;
  /** Bumped when frozen extents are let go: every layout is checked again (unchanged nodes keep theirs). */
  private epoch = 0;

  constructor(doc: GraphDocument) {
    this.current = doc;
  }

  get doc(): GraphDocument {
    return this.current;
  }

  /** Follows a new document; layouts of unchanged nodes are kept. */
  setDoc(doc: GraphDocument): void {
    this.current = doc;
    for (const key of [...this.cache.keys()])
      if (key !== '' && !Object.hasOwn(doc.groups, key.slice(2))) this.cache.delete(key);
  }

  /** Node layouts of a scope's graph, in its own units. */
  scopeLayouts(scope: Scope): Map<string, NodeLayout> {
    const doc = this.current;
    const key = scope.kind === 'root' ? '' : `g:${scope.id}`;
    const graph = scope.kind === 'root' ? doc : Object.hasOwn(doc.groups, scope.id) ? doc.groups[scope.id] : undefined;
    if (!graph) return new Map();
    const hit = this.cache.get(key);
    if (
      hit &&
      hit.epoch === this.epoch &&
      hit.nodes === graph.nodes &&
      hit.edges === graph.edges &&
      hit.groups === doc.groups
    )
      return hit.layouts;
    if (this.visiting.has(key)) return new Map(); // a definition that contains itself: drawn empty inside
    this.visiting.add(key);
    try {
      const layouts = layoutGraph(doc, graph.nodes, graph.edges, hit?.layouts, {
        scope,
        innerBounds: (g) => this.innerBounds(g),
      });
      this.cache.set(key, { epoch: this.epoch, nodes: graph.nodes, edges: graph.edges, groups: doc.groups, layouts });
      return layouts;
    } finally {
      this.visiting.delete(key);
    }
  }

  /** Node layouts of the graph at a path (empty when the path names nothing). */
  layouts(path: ScopePath): ReadonlyMap<string, NodeLayout> {
    const g = graphAtPath(this.current, path);
    return g ? this.scopeLayouts(g.scope) : new Map();
  }

  /** The extent of a definition's inner graph (its nodes' rectangles). */
  innerBounds(group: string): Rect | null {
    if (this.frozen?.has(group)) return this.frozen.get(group) ?? null;
    const layouts = this.scopeLayouts({ kind: 'group', id: group });
    const hit = this.boundsCache.get(group);
    let bounds: Rect | null;
    if (hit && hit.layouts === layouts) bounds = hit.bounds;
    else {
      bounds = union([...layouts.values()].map((l) => l.rect));
      this.boundsCache.set(group, { layouts, bounds });
    }
    this.frozen?.set(group, bounds);
    return bounds;
  }

  /**
   * While `on` (a drag, a slider), every frame keeps the extent its inner graph had when
   * the gesture began, so dragging a node towards a frame's edge does not rescale the
   * frame's contents under the pointer; the frames refit when the gesture ends.
   */
  freeze(on: boolean): void {
    if (on && !this.frozen) {
      this.frozen = new Map();
      for (const id of Object.keys(this.current.groups)) this.innerBounds(id);
    } else if (!on && this.frozen) {
      this.frozen = null;
      this.epoch++;
    }
  }

  /** The frame of group node `id` of the graph at `path`, or null when it is not a group node with a frame. */
  childFrame(path: ScopePath, id: string): ChildFrame | null {
    const l = this.layouts(path).get(id);
    if (!l?.inner || l.node.type !== GROUP_TYPE || l.node.group === undefined) return null;
    const bounds = this.innerBounds(l.node.group) ?? { x: 0, y: 0, w: 200, h: 100 };
    return { box: l.inner, transform: fitTransform(l.inner, bounds) };
  }

  /** The transform from the graph at `path` to the root graph's units; null when the path names nothing. */
  toRoot(path: ScopePath): ScopeTransform | null {
    let t = IDENTITY;
    for (let i = 0; i < path.length; i++) {
      const frame = this.childFrame(path.slice(0, i), path[i]);
      if (!frame) return null;
      t = compose(t, frame.transform);
    }
    return t;
  }

  /** The same camera in the units of the graph at `to` (the picture does not change). */
  convert(cam: Camera, to: ScopePath): Camera {
    const from = cam.path ?? ROOT_PATH;
    if (samePath(from, to)) return cam;
    const a = this.toRoot(from);
    const b = this.toRoot(to);
    if (!a || !b) return cam;
    const rx = cam.x * a.s + a.x,
      ry = cam.y * a.s + a.y;
    return { ...cam, x: (rx - b.x) / b.s, y: (ry - b.y) / b.s, zoom: (cam.zoom / a.s) * b.s, path: to };
  }

  /** Screen px of the graph at `path` seen through `cam`. */
  screenTransform(cam: Camera, path: ScopePath): ScreenTransform {
    const c = this.convert(cam, path);
    return { zoom: c.zoom, x: c.width / 2 - c.x * c.zoom, y: c.height / 2 - c.y * c.zoom };
  }

  /**
   * The camera in the deepest graph it is inside: a group whose frame holds the view's
   * centre and fills most of the view. Paths that no longer exist are cut back first.
   */
  normalize(cam: Camera): Camera {
    let c = cam;
    let path = c.path ?? ROOT_PATH;
    while (path.length > 0 && !this.toRoot(path)) path = path.slice(0, -1);
    if (path !== (c.path ?? ROOT_PATH)) c = { ...c, path };
    // out while the view is not inside the current group's frame
    while (path.length > 0) {
      const parent = path.slice(0, -1);
      const frame = this.childFrame(parent, path[path.length - 1]);
      const outer = this.convert(c, parent);
      if (frame && this.inside(outer, frame.box)) break;
      c = outer;
      path = parent;
    }
    // in while a group frame of the current graph holds the view
    for (let depth = 0; depth < 64; depth++) {
      const child = this.childAtCentre(c, path);
      if (!child) break;
      path = [...path, child];
      c = this.convert(c, path);
    }
    return c;
  }

  /** The group node of the graph at `path` whose frame the view is inside, if any. */
  private childAtCentre(cam: Camera, path: ScopePath): string | null {
    const layouts = this.layouts(path);
    const centre: Point = { x: cam.x, y: cam.y };
    for (const l of layouts.values()) {
      if (!l.inner || !contains(l.inner, centre)) continue;
      if (this.inside(cam, l.inner) && this.childFrame(path, l.node.id)) return l.node.id;
    }
    return null;
  }

  private inside(cam: Camera, box: Rect): boolean {
    if (!contains(box, { x: cam.x, y: cam.y })) return false;
    return box.w * cam.zoom >= INSIDE_FILL * cam.width || box.h * cam.zoom >= INSIDE_FILL * cam.height;
  }

  /** The outermost graph on the camera's path that must be drawn: deeper frames that cover the whole view hide everything around them. */
  drawRoot(cam: Camera): ScopePath {
    const path = cam.path ?? ROOT_PATH;
    let start: ScopePath = ROOT_PATH;
    for (let i = 0; i < path.length; i++) {
      const frame = this.childFrame(path.slice(0, i), path[i]);
      if (!frame) break;
      const t = this.screenTransform(cam, path.slice(0, i));
      const r = {
        x: frame.box.x * t.zoom + t.x,
        y: frame.box.y * t.zoom + t.y,
        w: frame.box.w * t.zoom,
        h: frame.box.h * t.zoom,
      };
      if (!(r.x <= 0 && r.y <= 0 && r.x + r.w >= cam.width && r.y + r.h >= cam.height)) break;
      start = path.slice(0, i + 1);
    }
    return start;
  }

  /** A camera showing a graph's nodes whole (Tab into a group, Home), in that graph's units. */
  framing(path: ScopePath, cam: Camera, margin = 40, maxZoom = 1.2): Camera {
    const layouts = this.layouts(path);
    const box = union([...layouts.values()].map((l) => l.rect)) ?? { x: -200, y: -100, w: 400, h: 200 };
    const w = Math.max(1, cam.width - 2 * margin),
      h = Math.max(1, cam.height - 2 * margin);
    const zoom = clamp(Math.min(w / Math.max(box.w, 1), h / Math.max(box.h, 1), maxZoom), 0.02, 16);
    return { ...cam, path, zoom, x: box.x + box.w / 2, y: box.y + box.h / 2 };
  }

  /** A rectangle of the graph at `path` in another graph's units (null when either path names nothing). */
  rectIn(rect: Rect, from: ScopePath, to: ScopePath): Rect | null {
    const a = this.toRoot(from),
      b = this.toRoot(to);
    if (!a || !b) return null;
    const root = applyRect(a, rect);
    return { x: (root.x - b.x) / b.s, y: (root.y - b.y) / b.s, w: root.w / b.s, h: root.h / b.s };
  }
}
