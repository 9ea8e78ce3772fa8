// Far-away cards keep their label as they shrink, fading it out, down to the smallest
// cards drawn as plain coloured blocks (drawNode's tiny-card path).
import { describe, expect, it } from 'vitest';
import { drawNode } from '../../src/editor/draw/drawNode';
import type { NodeLayout } from '../../src/editor/layout';

/** A 2D context that records the text drawn and the opacity it was drawn at. */
function recorder() {
  const texts: { text: string; alpha: number }[] = [];
  const ctx = new Proxy(
    {
      globalAlpha: 1,
      font: '',
      texts,
      measureText: (t: string) => ({ width: t.length * 6 }),
      fillText(this: { globalAlpha: number }, text: string) {
        texts.push({ text, alpha: this.globalAlpha });
      },
    },
    {
      get: (target, key) => (key in target ? (target as Record<string | symbol, unknown>)[key] : () => undefined),
      set: (target, key, value) => (((target as Record<string | symbol, unknown>)[key] = value), true),
    },
  );
  return { ctx: ctx as unknown as CanvasRenderingContext2D, texts };
}

const card = {
  node: { id: 'n', type: 'noise/perlin3' },
  title: 'Perlin',
  rect: { x: 0, y: 0, w: 176, h: 300 },
  header: { x: 0, y: 0, w: 176, h: 24 },
  color: '#884488',
  outputs: [],
  inputs: [],
  widgets: [],
  preview: null,
  code: null,
} as unknown as NodeLayout;
const state = { selected: false, active: false, preview: null, errors: [], codeMounted: false, hotWidget: null };

describe('card labels far away', () => {
  it('are drawn on cards too small for anything but their colour, fading out as they shrink', () => {
    const alphas = [0.3, 0.27, 0.23].map((zoom) => {
      const { ctx, texts } = recorder();
      drawNode(ctx, card, zoom, state);
      expect(
        texts.map((t) => t.text),
        `zoom ${zoom}`,
      ).toEqual(['Perlin']);
      return texts[0].alpha;
    });
    expect(alphas[0]).toBeGreaterThan(alphas[1]);
    expect(alphas[1]).toBeGreaterThan(alphas[2]);
  });

  it('are not drawn once a card is under 36 px on screen', () => {
    const { ctx, texts } = recorder();
    drawNode(ctx, card, 0.2, state);
    expect(texts).toEqual([]);
  });
});
