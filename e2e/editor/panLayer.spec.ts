/**
 * The pan layer (src/editor/draw/PanLayer.ts) changes how a pan is shown, not what: while a
 * middle-button drag pans, the graph canvas is not drawn and the layer, moved by its CSS
 * transform, holds the picture a full draw makes at that camera; once the pan rests, the
 * layer hides and the graph canvas holds exactly that picture.
 */
import { expect, test, type Page } from '@playwright/test';
import { settle } from './app';

test.use({ viewport: { width: 1280, height: 800 } });

/** The graph canvas's pixels. */
async function canvasPixels(page: Page): Promise<number[]> {
  return page.evaluate(() => {
    const c = (window as any).__texgraph.editor.canvas.element as HTMLCanvasElement;
    return Array.from(c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data);
  });
}

/** What the layer shows in the view: its pixels under the graph canvas, read at its transform's offset. */
async function layerPixels(page: Page): Promise<{ showing: boolean; data: number[] }> {
  return page.evaluate(() => {
    const under = (window as any).__texgraph.editor.canvas.element as HTMLCanvasElement;
    const layer = document.querySelector<HTMLCanvasElement>('.tg-pan-layer')!;
    const m = new DOMMatrix(getComputedStyle(layer).transform);
    const data = layer.getContext('2d')!.getImageData(-m.e, -m.f, under.width, under.height).data;
    return { showing: getComputedStyle(layer).display !== 'none', data: Array.from(data) };
  });
}

function differing(a: number[], b: number[]): number {
  let n = 0;
  for (let i = 0; i < a.length; i += 4) if (Math.abs(a[i] - b[i]) > 2 || Math.abs(a[i + 1] - b[i + 1]) > 2 || Math.abs(a[i + 2] - b[i + 2]) > 2) n++;
  return n / (a.length / 4);
}

/** Presses the middle button at the lower middle of the graph and drags by `steps` moves of (dx, dy), a frame each. */
async function dragPan(page: Page, steps: number, dx: number, dy: number): Promise<void> {
  const box = (await page.locator('.tg-graph-canvas').boundingBox())!;
  const from = { x: box.x + box.width * 0.5, y: box.y + box.height * 0.85 };
  await page.mouse.move(from.x, from.y);
  await page.mouse.down({ button: 'middle' });
  for (let i = 1; i <= steps; i++) {
    await page.mouse.move(from.x + i * dx, from.y + i * dy);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r(null))));
  }
}

/** The exact picture at the current camera, drawn into the graph canvas with the layer off. */
async function exactPixels(page: Page): Promise<number[]> {
  await page.evaluate(() => {
    const ed = (window as any).__texgraph.editor;
    ed.panLayer.enabled = false;
    ed.redraw();
    ed.canvas.drawNow();
  });
  return canvasPixels(page);
}

test('a pan moves the layer, leaves the graph canvas alone, and rests on the exact picture', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  const before = await canvasPixels(page);
  const hits0 = await page.evaluate(() => (window as any).__texgraph.editor.panLayer.hits as number);
  await dragPan(page, 20, 6.37, -3.13);
  const moved = await page.evaluate(() => ({ hits: (window as any).__texgraph.editor.panLayer.hits as number, transform: getComputedStyle(document.querySelector('.tg-pan-layer')!).transform }));
  expect(moved.hits - hits0).toBeGreaterThan(5);
  expect(moved.transform).not.toBe('none');
  // the graph canvas was not drawn while the layer moved, and still gets the pointer (hover readouts, the next drag)
  expect(differing(await canvasPixels(page), before)).toBe(0);
  expect(await page.evaluate(() => {
    const c = (window as any).__texgraph.editor.canvas.element as HTMLCanvasElement, r = c.getBoundingClientRect();
    return document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2) === c;
  })).toBe(true);
  // rest without releasing: the exact frame comes by itself, and the layer hides
  await page.waitForTimeout(400);
  await settle(page);
  expect((await layerPixels(page)).showing).toBe(false);
  const rested = await canvasPixels(page);
  expect(differing(rested, before)).toBeGreaterThan(0.05);
  expect(differing(rested, await exactPixels(page))).toBe(0);
  await page.mouse.up({ button: 'middle' });
  await page.evaluate(() => ((window as any).__texgraph.editor.panLayer.enabled = true));
  await settle(page);
  await page.screenshot({ path: test.info().outputPath('after-pan.png') });
});

test('mid-pan, the layer shows the picture a full draw makes at that camera', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  // whole-pixel moves at zoom 1: the layer's offset is exact, so the pictures match pixel for pixel
  await page.evaluate(() => {
    const ed = (window as any).__texgraph.editor;
    ed.setCamera({ ...ed.camera, zoom: 1 });
  });
  await settle(page);
  // far enough to leave the layer's margin: the layer is drawn again, ahead of the pan
  await dragPan(page, 30, -11, 4);
  const layerDraws = await page.evaluate(() => ({ draws: (window as any).__texgraph.editor.panLayer.draws as number, shifted: (window as any).__texgraph.editor.panLayer.shifted as number }));
  expect(layerDraws.draws).toBeGreaterThan(1);
  // and drawn again by moving its pixels and drawing only the strips the move uncovered
  expect(layerDraws.shifted).toBeGreaterThan(0);
  const layer = await layerPixels(page);
  expect(layer.showing).toBe(true);
  const exact = await exactPixels(page);
  // the same picture but for anti-aliasing along a long wire (a few hundred of 750,000
  // pixels): the layer's canvas is larger, and curves are clipped against its bounds
  expect(differing(layer.data, exact)).toBeLessThan(0.001);
  await page.mouse.up({ button: 'middle' });
  await page.screenshot({ path: test.info().outputPath('mid-pan.png') });
});
