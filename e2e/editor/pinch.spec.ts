/**
 * Pinch zoom on the graph canvas: a two-finger touch pinch (CDP Input.dispatchTouchEvent,
 * as a touch screen sends it) and a trackpad pinch (Chromium's ctrl+wheel), each checked
 * against the gesture's geometry: the zoom changes by the ratio of the finger distances
 * (exp(-deltaY / 100) for the wheel), and the graph point under the gesture's centre stays
 * under it (moving with the centre when both fingers move).
 */
import { expect, test, type Page } from '@playwright/test';
import { settle } from './app';

test.use({ viewport: { width: 1200, height: 800 }, hasTouch: true });

type Point = { x: number; y: number };

/** The camera's zoom and the graph point under a page point. */
async function under(page: Page, at: Point): Promise<{ zoom: number; wx: number; wy: number }> {
  return page.evaluate(({ x, y }) => {
    const ed = (window as any).__texgraph.editor;
    const c = ed.camera,
      r = ed.canvas.element.getBoundingClientRect();
    return {
      zoom: c.zoom,
      wx: (x - r.left - c.width / 2) / c.zoom + c.x,
      wy: (y - r.top - c.height / 2) / c.zoom + c.y,
    };
  }, at);
}

/** Two fingers from centre `from` at distance `d0` to centre `to` at distance `d1` (horizontal), in `steps` moves. */
async function touchPinch(page: Page, from: Point, to: Point, d0: number, d1: number, steps = 12): Promise<void> {
  const cdp = await page.context().newCDPSession(page);
  const fingers = (t: number) => {
    const cx = from.x + (to.x - from.x) * t,
      cy = from.y + (to.y - from.y) * t,
      h = (d0 + (d1 - d0) * t) / 2;
    return [
      { x: cx - h, y: cy, id: 1 },
      { x: cx + h, y: cy, id: 2 },
    ];
  };
  const [a, b] = fingers(0);
  // one finger, then the second: the way hands touch down
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [a] });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [a, b] });
  for (let i = 1; i <= steps; i++)
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: fingers(i / steps) });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await cdp.detach();
}

test("a two-finger touch pinch zooms around the fingers' centre and pans with it", async ({ page }) => {
  await page.goto('/');
  await settle(page);
  await page.evaluate(() => {
    const ed = (window as any).__texgraph.editor;
    ed.setCamera({ ...ed.camera, zoom: 0.5 });
  });
  const box = (await page.locator('.tg-graph-canvas').boundingBox())!;
  const centre = { x: Math.round(box.x + box.width * 0.4), y: Math.round(box.y + box.height * 0.55) };
  const docBefore = await page.evaluate(() => JSON.stringify((window as any).__texgraph.editor.doc));
  // spread: 80 px apart -> 200 px apart, the centre still
  const before = await under(page, centre);
  await touchPinch(page, centre, centre, 80, 200);
  const after = await under(page, centre);
  console.log(
    `touch pinch 80 -> 200 px: zoom ${before.zoom.toFixed(3)} -> ${after.zoom.toFixed(3)} (x${(after.zoom / before.zoom).toFixed(3)}), point under the centre moved ${Math.hypot(after.wx - before.wx, after.wy - before.wy).toFixed(4)} graph units`,
  );
  expect(after.zoom / before.zoom).toBeCloseTo(200 / 80, 2);
  expect(after.wx).toBeCloseTo(before.wx, 1);
  expect(after.wy).toBeCloseTo(before.wy, 1);
  // pinch closed while the centre moves: the point under the start centre ends under the end centre
  const end = { x: centre.x + 90, y: centre.y - 40 };
  const start = await under(page, centre);
  await touchPinch(page, centre, end, 160, 80);
  const moved = await under(page, end);
  expect(moved.zoom / start.zoom).toBeCloseTo(0.5, 2);
  expect(moved.wx).toBeCloseTo(start.wx, 0);
  expect(moved.wy).toBeCloseTo(start.wy, 0);
  // a pinch changes the view only: no node moved, nothing selected by the first finger's drag
  expect(await page.evaluate(() => JSON.stringify((window as any).__texgraph.editor.doc))).toBe(docBefore);
});

test('a trackpad pinch (ctrl+wheel) zooms by exp(-deltaY/100) around the pointer', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  const box = (await page.locator('.tg-graph-canvas').boundingBox())!;
  const at = { x: Math.round(box.x + box.width * 0.7), y: Math.round(box.y + box.height * 0.3) };
  await page.mouse.move(at.x, at.y);
  const before = await under(page, at);
  // closing the pinch: positive deltaY, zooming out
  await page.keyboard.down('Control');
  for (let i = 0; i < 5; i++) await page.mouse.wheel(0, 6);
  await page.keyboard.up('Control');
  await expect.poll(async () => (await under(page, at)).zoom).toBeCloseTo(before.zoom * Math.exp(-0.3), 4);
  const after = await under(page, at);
  expect(after.wx).toBeCloseTo(before.wx, 2);
  expect(after.wy).toBeCloseTo(before.wy, 2);
});
