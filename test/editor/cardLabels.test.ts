// Far-away card labels: shortened only as far as their neighbours on the same row need,
// so that no two overlap at any zoom.
import { describe, expect, it } from 'vitest';
import { CARD_LABEL_PX, cardLabelWidths } from '../../src/editor/draw/cardLabels';
import type { NodeLayout } from '../../src/editor/layout';

/** A layout with what the label widths read: the card rectangle and the title. */
function card(title: string, x: number, y: number, w = 150): NodeLayout {
  return { title, rect: { x, y, w, h: 200 } } as NodeLayout;
}

/** 6 screen px per character at CARD_LABEL_PX. */
const textWidth = (title: string) => title.length * 6;

/** The screen extent [left, right] of each label at `zoom`, drawn centred above its card. */
function extents(cards: NodeLayout[], zoom: number): [number, number][] {
  const widths = cardLabelWidths(cards, zoom, textWidth);
  return cards.map((c) => {
    const w = Math.min(widths.get(c)!, textWidth(c.title) / zoom) * zoom;
    const cx = (c.rect.x + c.rect.w / 2) * zoom;
    return [cx - w / 2, cx + w / 2];
  });
}

describe('card label widths', () => {
  const row = ['Rotate about z', 'sin(x + turbulence)', 'Sine to a power', 'Out', 'White to brown'].map((t, i) =>
    card(t, i * 180, 0),
  );

  it('keep the whole title while there is room', () => {
    const widths = cardLabelWidths(row, 1, textWidth);
    for (const c of row) expect(widths.get(c)).toBe(Math.min(textWidth(c.title), 1.5 * c.rect.w));
  });

  it('never overlap their neighbours on a row, at any zoom', () => {
    for (const zoom of [0.2, 0.3, 0.36, 0.43, 0.48]) {
      const e = extents(row, zoom);
      for (let i = 1; i < e.length; i++)
        expect(e[i][0] - e[i - 1][1], `labels ${i - 1} and ${i} at zoom ${zoom}`).toBeGreaterThanOrEqual(8 - 1e-9);
    }
  });

  it('let a label use what a short neighbour leaves', () => {
    const zoom = 0.3;
    const pair = [card('Out', 0, 0, 100), card('White to brown', 120, 0, 100)];
    const widths = cardLabelWidths(pair, zoom, textWidth);
    const span = 120 - 8 / zoom;
    expect(widths.get(pair[0])).toBe(textWidth('Out') / zoom);
    // more than half the span between the centres: all that the short label leaves
    expect(widths.get(pair[1])!).toBeCloseTo(2 * span - textWidth('Out') / zoom, 6);
    expect(widths.get(pair[1])!).toBeGreaterThan(span);
  });

  it('do not shorten labels of cards on other rows', () => {
    const zoom = 0.3;
    const stacked = [card('Turbulence 3 octaves', 0, 0), card('Turbulence strength', 0, 300)];
    const widths = cardLabelWidths(stacked, zoom, textWidth);
    for (const c of stacked) expect(widths.get(c)).toBe(Math.min(textWidth(c.title) / zoom, 1.5 * c.rect.w));
    // cards whose tops are within a label's height of each other share a row
    const near = [card('Turbulence 3 octaves', 0, 0), card('Turbulence strength', 100, (CARD_LABEL_PX + 2) / zoom)];
    const w2 = cardLabelWidths(near, zoom, textWidth);
    expect(w2.get(near[0])! + w2.get(near[1])!).toBeLessThanOrEqual(2 * (100 - 8 / zoom) + 1e-9);
  });

  it('hide the labels of cards stacked on the same centre', () => {
    const same = [card('Noise', 0, 0), card('Noise copy', 0, 5)];
    for (const w of cardLabelWidths(same, 0.4, textWidth).values()) expect(w).toBe(0);
  });
});
