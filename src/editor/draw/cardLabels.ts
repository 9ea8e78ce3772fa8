/**
 * How wide each far-away card label may be. A label is drawn at a constant screen size
 * centred above its card, so zooming out packs labels closer while their text stays as
 * wide: next to each other on one row they would run into one another. Each label is
 * shortened only as far as its neighbours on the same row need.
 */
import type { NodeLayout } from '../layout';

/** The label's font size on screen (px). */
export const CARD_LABEL_PX = 11;
/** A label too wide for its room wraps onto at most this many lines before it is cut. */
export const CARD_LABEL_LINES = 2;
/** Screen px kept free between two labels side by side. */
const GAP_PX = 8;
/** Even alone, a label is at most this many card widths wide. */
export const MAX_CARD_WIDTHS = 1.5;

/**
 * The most world units each card label may take. `textWidth` is a title's width on
 * screen at CARD_LABEL_PX. Labels whose cards' tops are within a label's height of each
 * other share a row; a pair too close for both texts gives each at least half the space
 * between their centres, and more to one whose neighbour is short.
 */
export function cardLabelWidths(
  layouts: Iterable<NodeLayout>,
  zoom: number,
  textWidth: (title: string) => number,
): Map<NodeLayout, number> {
  const row = (CARD_LABEL_PX + 4) / zoom;
  const gap = GAP_PX / zoom;
  const items = [...layouts]
    .map((l) => ({
      l,
      cx: l.rect.x + l.rect.w / 2,
      y: l.rect.y,
      want: Math.min(textWidth(l.title) / zoom, l.rect.w * MAX_CARD_WIDTHS),
    }))
    .sort((a, b) => a.y - b.y);
  const limit = new Map<NodeLayout, number>(items.map((i) => [i.l, i.want]));
  for (let i = 0; i < items.length; i++) {
    const a = items[i];
    for (let j = i + 1; j < items.length && items[j].y - a.y < row; j++) {
      const b = items[j];
      const span = Math.abs(a.cx - b.cx) - gap;
      if (span >= (a.want + b.want) / 2) continue;
      // each label's half may take what the other's half leaves of the span, and at least half of it
      const room = (other: number) => Math.max(0, Math.max(2 * span - other, span));
      limit.set(a.l, Math.min(limit.get(a.l)!, room(b.want)));
      limit.set(b.l, Math.min(limit.get(b.l)!, room(a.want)));
    }
  }
  return limit;
}
