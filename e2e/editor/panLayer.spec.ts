/**
 * The pan layer (src/editor/draw/PanLayer.ts) changes how a pan is shown, not what: while a
 * middle-button drag pans, the graph canvas is not drawn and the layer of tiles, moved by its CSS
 * transform, holds the picture a full draw makes at that camera; once the pan rests, the
 * layer hides and the graph canvas holds exactly that picture.
 */
import { expect, test, type Page } from '@playwright/test';
import { settle } from './app';

test.use({ viewport: { width: 1280, height: 800 } });

// Pictures are kept and compared in the page: sending millions of channel values out of
// the browser cost most of this file's time (seconds a picture at 2x device pixels).

/**
 * Keeps a picture in the page as `name`: 'canvas', the graph canvas's pixels; 'layer', what
 * the layer shows in the view (its tiles put together where they are on screen, over the
 * graph canvas's area: a pixel no tile covers stays transparent, and differs); 'exact', the
 * exact picture at the current camera, drawn into the graph canvas with the layer off.
 * Returns whether the layer shows and how many tiles it shows.
 */
async function keep(
  page: Page,
  name: string,
  what: 'canvas' | 'layer' | 'exact',
): Promise<{ showing: boolean; tiles: number }> {
  return page.evaluate(
    ([name, what]) => {
      const w = window as any;
      const ed = w.__texgraph.editor;
      const under = ed.canvas.element as HTMLCanvasElement;
      const layer = document.querySelector<HTMLElement>('.tg-pan-layer');
      const tiles = layer ? [...layer.querySelectorAll('canvas')].filter((c) => c.style.display !== 'none') : [];
      const showing = layer !== null && getComputedStyle(layer).display !== 'none';
      let data: Uint8ClampedArray;
      if (what === 'layer') {
        const dpr = under.width / under.getBoundingClientRect().width;
        const out = document.createElement('canvas');
        out.width = under.width;
        out.height = under.height;
        const ctx = out.getContext('2d')!;
        const u = under.getBoundingClientRect();
        for (const t of tiles) {
          const r = t.getBoundingClientRect();
          ctx.drawImage(t, Math.round((r.left - u.left) * dpr), Math.round((r.top - u.top) * dpr));
        }
        data = ctx.getImageData(0, 0, out.width, out.height).data;
      } else {
        if (what === 'exact') {
          ed.panLayer.enabled = false;
          ed.redraw();
          ed.canvas.drawNow();
        }
        data = under.getContext('2d')!.getImageData(0, 0, under.width, under.height).data;
      }
      (w.__kept ??= {})[name] = data;
      return { showing, tiles: tiles.length };
    },
    [name, what] as const,
  );
}

/**
 * The share of pixels of two kept pictures that differ by more than `levels` in a channel.
 * Mid-pan the layer's tiles are drawn through their own clips: Skia's anti-aliasing of a
 * 1 px grid line or a wire then comes out a level or three apart from a whole-view draw,
 * along a tile's length.
 */
async function differing(page: Page, a: string, b: string, levels = 2): Promise<number> {
  return page.evaluate(
    ([a, b, levels]) => {
      const kept = (window as any).__kept as Record<string, Uint8ClampedArray>;
      const x = kept[a],
        y = kept[b];
      if (x.length !== y.length) return 1;
      let n = 0;
      for (let i = 0; i < x.length; i += 4)
        if (
          Math.abs(x[i] - y[i]) > levels ||
          Math.abs(x[i + 1] - y[i + 1]) > levels ||
          Math.abs(x[i + 2] - y[i + 2]) > levels
        )
          n++;
      return n / (x.length / 4);
    },
    [a, b, levels] as const,
  );
}

/**
 * How long a pan waits without a move before it rests, in these tests: long enough that a
 * drag step stalled by a loaded machine (the editor's own 250 ms) does not end the pan.
 */
const REST_MS = 4000;

/** Presses the middle button at the lower middle of the graph and drags by `steps` moves of (dx, dy), a frame each. */
async function dragPan(page: Page, steps: number, dx: number, dy: number): Promise<void> {
  await page.evaluate((ms) => ((window as any).__texgraph.editor.panRestMs = ms), REST_MS);
  const box = (await page.locator('.tg-graph-canvas').boundingBox())!;
  const from = { x: box.x + box.width * 0.5, y: box.y + box.height * 0.85 };
  await page.mouse.move(from.x, from.y);
  await page.mouse.down({ button: 'middle' });
  for (let i = 1; i <= steps; i++) {
    await page.mouse.move(from.x + i * dx, from.y + i * dy);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r(null))));
  }
}

/** Opens the app at zoom 1: whole-pixel moves there leave the layer's offset exact, so the pictures match pixel for pixel. */
async function openAtZoom1(page: Page): Promise<void> {
  await page.goto('/');
  await settle(page);
  await page.evaluate(() => {
    const ed = (window as any).__texgraph.editor;
    ed.setCamera({ ...ed.camera, zoom: 1 });
  });
  await settle(page);
}

test('a pan moves the layer, leaves the graph canvas alone, and rests on the exact picture', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  await keep(page, 'before', 'canvas');
  const hits0 = await page.evaluate(() => (window as any).__texgraph.editor.panLayer.hits as number);
  await dragPan(page, 20, 6.37, -3.13);
  const moved = await page.evaluate(() => ({
    hits: (window as any).__texgraph.editor.panLayer.hits as number,
    transform: getComputedStyle(document.querySelector('.tg-pan-layer')!).transform,
  }));
  expect(moved.hits - hits0).toBeGreaterThan(5);
  expect(moved.transform).not.toBe('none');
  // the graph canvas was not drawn while the layer moved, and still gets the pointer (hover readouts, the next drag)
  await keep(page, 'during', 'canvas');
  expect(await differing(page, 'during', 'before')).toBe(0);
  expect(
    await page.evaluate(() => {
      const c = (window as any).__texgraph.editor.canvas.element as HTMLCanvasElement,
        r = c.getBoundingClientRect();
      return document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2) === c;
    }),
  ).toBe(true);
  // rest without releasing: the exact frame comes by itself, and the layer hides
  await expect
    .poll(() => page.evaluate(() => getComputedStyle(document.querySelector('.tg-pan-layer')!).display), {
      timeout: REST_MS + 30_000,
    })
    .toBe('none');
  await settle(page);
  expect((await keep(page, 'layer', 'layer')).showing).toBe(false);
  await keep(page, 'rested', 'canvas');
  expect(await differing(page, 'rested', 'before')).toBeGreaterThan(0.05);
  await keep(page, 'exact', 'exact');
  expect(await differing(page, 'rested', 'exact')).toBe(0);
  await page.mouse.up({ button: 'middle' });
  await page.evaluate(() => ((window as any).__texgraph.editor.panLayer.enabled = true));
  await settle(page);
  await page.screenshot({ path: test.info().outputPath('after-pan.png') });
});

test('mid-pan, the layer shows the picture a full draw makes at that camera', async ({ page }) => {
  await openAtZoom1(page);
  // far enough to need tiles beyond the first view's: they were drawn ahead of the pan, before it reached them
  await dragPan(page, 30, -11, 4);
  const counts = await page.evaluate(() => {
    const l = (window as any).__texgraph.editor.panLayer;
    return { draws: l.draws as number, tiles: l.tilesDrawn as number, ahead: l.ahead as number };
  });
  expect(counts.draws).toBeGreaterThan(1);
  expect(counts.ahead).toBeGreaterThan(0);
  expect(counts.tiles).toBeGreaterThan(counts.ahead);
  const layer = await keep(page, 'layer', 'layer');
  expect(layer.showing).toBe(true);
  expect(layer.tiles).toBeGreaterThan(1);
  await keep(page, 'exact', 'exact');
  // the same picture but for anti-aliasing (a few hundred of 750,000 pixels)
  expect(await differing(page, 'layer', 'exact', 4)).toBeLessThan(0.001);
  await page.mouse.up({ button: 'middle' });
  await page.screenshot({ path: test.info().outputPath('mid-pan.png') });
});

test('previews that land mid-pan are drawn again in their tiles; the layer goes on', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  // another example, opened just before the pan: its previews compile and land while the pan goes on
  await page.evaluate(async () => {
    const ed = (window as any).__texgraph.editor;
    ed.load(await (await fetch('/examples/fire.json')).json());
    // zoom 1 about a whole-pixel centre: the layer's offsets are exact, so the pictures match pixel for pixel
    ed.setCamera({ ...ed.camera, zoom: 1, x: Math.round(ed.camera.x), y: Math.round(ed.camera.y) });
    await new Promise((r) => requestAnimationFrame(() => r(null)));
  });
  await dragPan(page, 3, -3, 1);
  const before = await page.evaluate(() => {
    const w = window as any,
      l = w.__texgraph.editor.panLayer;
    w.__previewsIdle = false;
    void w.__texgraph.app.previews.whenIdle().then(() => (w.__previewsIdle = true));
    return {
      starts: l.starts as number,
      tiles: l.tilesDrawn as number,
      busy: w.__texgraph.app.previews.busy as boolean,
    };
  });
  expect(before.busy).toBe(true);
  const box = (await page.locator('.tg-graph-canvas').boundingBox())!;
  let x = box.x + box.width * 0.5 - 9,
    idle = false;
  for (let i = 0; i < 600 && !idle; i++) {
    await page.mouse.move((x -= 1), box.y + box.height * 0.85 + 3);
    idle = await page.evaluate(
      () => new Promise((r) => requestAnimationFrame(() => r((window as any).__previewsIdle as boolean))),
    );
  }
  expect(idle).toBe(true);
  // a few more frames: tiles under the last preview to land are drawn at the next pan frame
  for (let i = 0; i < 3; i++) {
    await page.mouse.move((x -= 1), box.y + box.height * 0.85 + 3);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r(null))));
  }
  const after = await page.evaluate(() => ({
    starts: (window as any).__texgraph.editor.panLayer.starts as number,
    tiles: (window as any).__texgraph.editor.panLayer.tilesDrawn as number,
  }));
  expect(after.starts).toBe(before.starts);
  expect(after.tiles).toBeGreaterThan(before.tiles);
  expect((await keep(page, 'layer', 'layer')).showing).toBe(true);
  await keep(page, 'exact', 'exact');
  expect(await differing(page, 'layer', 'exact', 4)).toBeLessThan(0.001);
  await page.mouse.up({ button: 'middle' });
});

test.describe('at 2x device pixels', () => {
  test.use({ deviceScaleFactor: 2 });

  test('a long pan there and back keeps its tiles to a byte budget, and still shows the exact picture', async ({
    page,
  }) => {
    await openAtZoom1(page);
    const sample = () =>
      page.evaluate(() => {
        const ed = (window as any).__texgraph.editor;
        const c = ed.canvas.element as HTMLCanvasElement;
        const td = 1024;
        // the view's tiles and the ring drawn ahead: kept whatever the budget
        const ring = (Math.ceil(c.width / td) + 3) * (Math.ceil(c.height / td) + 3) * td * td * 4;
        return {
          bytes: ed.panLayer.tileBytes as number,
          bound: Math.max(64 * 2 ** 20, ring),
          tiles: ed.panLayer.tilesDrawn as number,
        };
      });
    const seen: { bytes: number; bound: number; tiles: number }[] = [];
    const box = (await page.locator('.tg-graph-canvas').boundingBox())!;
    const from = { x: box.x + box.width * 0.5, y: box.y + box.height * 0.5 };
    await page.evaluate((ms) => ((window as any).__texgraph.editor.panRestMs = ms), REST_MS);
    await page.mouse.move(from.x, from.y);
    await page.mouse.down({ button: 'middle' });
    // 2,400 CSS px right and back: ten tiles' width of layer at 1024 device px a tile
    const path = [
      ...Array.from({ length: 30 }, (_, i) => -(i + 1) * 80),
      ...Array.from({ length: 30 }, (_, i) => -2400 + (i + 1) * 80),
    ];
    for (const [k, dx] of path.entries()) {
      await page.mouse.move(from.x + dx, from.y + (k % 2));
      await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r(null))));
      if (k % 3 === 2) seen.push(await sample());
    }
    const last = seen.at(-1)!;
    // the pan drew far more tiles than the budget holds, so tiles were freed as it went
    expect(last.tiles * 1024 * 1024 * 4).toBeGreaterThan(2 * last.bound);
    for (const s of seen) expect(s.bytes, `tile bytes ${s.bytes} against ${s.bound}`).toBeLessThanOrEqual(s.bound);
    expect((await keep(page, 'layer', 'layer')).showing).toBe(true);
    await keep(page, 'exact', 'exact');
    expect(await differing(page, 'layer', 'exact', 4)).toBeLessThan(0.001);
    await page.mouse.up({ button: 'middle' });
  });
});
