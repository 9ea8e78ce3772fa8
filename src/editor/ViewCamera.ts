/**
 * Where the graph editor looks: the camera (in the deepest group it is inside), the framing
 * commands and their animation. A move tells the view to draw a frame; once the camera has
 * stood still a moment the view is saved with the document.
 */
import { frameRect, lerpCamera, zoomAt, type Camera } from './camera';
import { union } from './geometry';
import type { Scene } from './scopes/Scene';
import { ROOT_PATH, type ScopePath } from './scopes/scopePath';

/** How long the camera stands still before the view is saved with the document (ms). */
const SETTLE_MS = 400;

export interface ViewCameraHooks {
  /** Every move (a new frame, the breadcrumb). */
  moved(): void;
  /** The camera stood still: the view to save. */
  settled(camera: Camera): void;
}

export class ViewCamera {
  private cam: Camera;
  private animation: number | null = null;
  private settle: ReturnType<typeof setTimeout> | null = null;

  constructor(
    private readonly scene: Scene,
    initial: Camera,
    private readonly hooks: ViewCameraHooks,
  ) {
    this.cam = initial;
  }

  get current(): Camera {
    return this.cam;
  }

  /** The graph the camera is in: [] at the root, else the group instance path (what the breadcrumb shows). */
  get path(): ScopePath {
    return this.cam.path ?? ROOT_PATH;
  }

  /** Moves the camera; it is then expressed in the deepest group it is inside (the picture does not change). */
  set(c: Camera): void {
    this.cam = this.scene.normalize(c);
    this.hooks.moved();
    if (this.settle) clearTimeout(this.settle);
    this.settle = setTimeout(() => this.hooks.settled(this.cam), SETTLE_MS);
  }

  /** The same picture expressed in the graph at `path` (the group it was in went away): no frame, nothing saved. */
  moveInto(path: ScopePath): void {
    this.cam = this.scene.convert(this.cam, path);
  }

  /** The camera in the units of the graph at `path`. */
  in(path: ScopePath): Camera {
    return this.scene.convert(this.cam, path);
  }

  /** Whether a framing animation is running (tests wait for it to settle). */
  get animating(): boolean {
    return this.animation !== null;
  }

  /** Moves the camera to `target` (in any graph's units), animated over `ms`: in the units of the graph both ends share, zoom geometric. */
  animateTo(target: Camera, animate: boolean, ms = 260): void {
    if (this.animation !== null) cancelAnimationFrame(this.animation);
    if (!animate) {
      this.set(target);
      return;
    }
    const a = this.path,
      b = target.path ?? ROOT_PATH;
    let common = 0;
    while (common < a.length && common < b.length && a[common] === b[common]) common++;
    const shared = a.slice(0, common);
    const from = this.scene.convert(this.cam, shared);
    const to = this.scene.convert({ ...target, width: this.cam.width, height: this.cam.height }, shared);
    const t0 = performance.now();
    const step = () => {
      const t = Math.min(1, (performance.now() - t0) / ms);
      const e = t < 0.5 ? 4 * t * t * t : 1 - Math.pow(-2 * t + 2, 3) / 2;
      this.set(lerpCamera(from, { ...to, width: this.cam.width, height: this.cam.height }, e));
      this.animation = t < 1 ? requestAnimationFrame(step) : null;
    };
    this.animation = requestAnimationFrame(step);
  }

  /** Frames every node of the graph the view is in (Home). */
  frameAll(animate = true): void {
    this.animateTo(this.scene.framing(this.path, this.cam, 60, 1.2), animate);
  }

  /** Frames the nodes `ids` of the graph at `path` (numpad . / F); every node when none of them is there. */
  frameNodes(ids: Iterable<string>, path: ScopePath, animate = true): void {
    const laid = this.scene.layouts(path);
    const box = union([...ids].flatMap((id) => (laid.get(id) ? [laid.get(id)!.rect] : [])));
    if (box) this.animateTo(frameRect(this.scene.convert(this.cam, path), box, 80, 4), animate);
    else this.frameAll(animate);
  }

  /** Zooms to make a node's code box editable (what a user does by wheeling in on it). */
  zoomToCode(id: string, animate = true, path: ScopePath = ROOT_PATH): void {
    const l = this.scene.layouts(path).get(id);
    if (!l?.code) return;
    const here = this.scene.convert(this.cam, path);
    const zoom = Math.min(14, Math.max(10.5 / l.code.font, here.zoom));
    const r = l.code.rect;
    this.animateTo(
      { ...here, zoom, x: r.x + r.w / 2, y: r.y + Math.min(r.h / 2, this.cam.height / zoom / 2 - 10) },
      animate,
    );
  }

  /** Zooms by a factor around the view's centre (keyboard +/-). */
  zoomBy(factor: number): void {
    this.set(zoomAt(this.cam, { x: this.cam.width / 2, y: this.cam.height / 2 }, factor));
  }

  dispose(): void {
    if (this.animation !== null) cancelAnimationFrame(this.animation);
    if (this.settle) clearTimeout(this.settle);
  }
}
