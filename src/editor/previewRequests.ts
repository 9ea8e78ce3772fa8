/** Which node previews a frame asks PreviewService for: the nodes it showed with a picture, at the size they are drawn. */
import type { PreviewRequest } from '../render/preview/PreviewService';
import { previewKey } from '../render/preview/PreviewService';
import type { ShownNode } from './draw/drawScene';
import { detailAlpha } from './semanticZoom';
import { shownPreviewRect } from './shownPreviewRect';

/** A node inside a group shows its preview once its card is this wide on screen (CSS px): big enough to show a picture. */
const MIN_INNER_CARD_PX = 40;

export function previewRequests(shown: readonly ShownNode[], dpr: number): PreviewRequest[] {
  const reqs: PreviewRequest[] = [];
  for (const { path, id, layout: l, transform: t } of shown) {
    if (!l.preview) continue;
    if (path.length > 0 && l.rect.w * t.zoom < MIN_INNER_CARD_PX) continue;
    const size = Math.round(shownPreviewRect(l, detailAlpha(t.zoom))!.w * t.zoom * dpr);
    const mode = l.node.preview === 'sphere' || l.node.preview === 'plot' ? l.node.preview : 'slice';
    reqs.push({ key: previewKey(path, id), path, node: id, size, mode });
  }
  return reqs;
}
