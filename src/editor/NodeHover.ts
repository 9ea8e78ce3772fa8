/**
 * What the pointer is over while no tool has it: the widget a press would drag (drawn hot)
 * and, over a node's preview, the value under the cursor (HoverReadout).
 */
import type { NodeInstance, Edge } from '../graph/types';
import { previewKey, type PreviewService } from '../render/preview/PreviewService';
import type { Camera } from './camera';
import { portMeaning } from './componentLabels';
import { contains, type Point } from './geometry';
import type { Hit } from './hitTest';
import { HoverReadout } from './HoverReadout';
import type { Scene } from './scopes/Scene';
import type { ScopePath } from './scopes/scopePath';
import { detailAlpha } from './semanticZoom';
import { shownPreviewRect } from './shownPreviewRect';

/** What the hover uses of the graph editor (Editor implements it). */
export interface HoverHost {
  readonly scene: Scene;
  readonly camera: Camera;
  /** The graph under the pointer. */
  readonly toolPath: ScopePath;
  graphAt(path: ScopePath): { readonly nodes: readonly NodeInstance[]; readonly edges: readonly Edge[] };
  redraw(): void;
}

export class NodeHover {
  /** The widget under the pointer. */
  hot: { node: string; widget: string } | null = null;
  private readonly readout: HoverReadout;

  constructor(
    parent: HTMLElement,
    private readonly host: HoverHost,
    private readonly previews: PreviewService | null,
  ) {
    this.readout = new HoverReadout(parent);
  }

  /** The pointer moved over `hit` (in the graph under it), at a screen point. */
  update(hit: Hit, screen: Point): void {
    const hot = hit.kind === 'widget' ? { node: hit.node, widget: hit.widget.param } : null;
    if (hot?.node !== this.hot?.node || hot?.widget !== this.hot?.widget) {
      this.hot = hot;
      this.host.redraw();
    }
    // far away the preview fills the card (shownPreviewRect), beyond the layout's preview rectangle
    const path = this.host.toolPath;
    const l =
      'node' in hit && hit.kind !== 'socket' && hit.kind !== 'widget'
        ? this.host.scene.layouts(path).get(hit.node)
        : undefined;
    const t = this.host.scene.screenTransform(this.host.camera, path);
    const r = l ? shownPreviewRect(l, detailAlpha(t.zoom)) : null;
    const world = { x: (screen.x - t.x) / t.zoom, y: (screen.y - t.y) / t.zoom };
    if (l && r && this.previews && contains(r, world)) {
      const value = this.previews.valueAt(previewKey(path, l.node.id), (world.x - r.x) / r.w, (world.y - r.y) / r.h);
      this.readout.show(screen, value, portMeaning(this.host.graphAt(path), l.node.id));
    } else this.readout.hide();
  }

  /** The pointer left the canvas. */
  hide(): void {
    this.readout.hide();
  }
}
