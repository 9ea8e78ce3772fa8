/**
 * A fresh node of each noise type looks right the first time: its preview, at the zoom
 * that frames them all, shows a clear pattern (mid-grey on average, wide contrast, little
 * clipped black), is marked with the range it is mapped from, and 'raw' mode clips the negative
 * half; the inspector shows an unconnected p as the texture position it reads. The
 * screenshot is kept (fresh-noise.png) for a look.
 */
import { expect, test, type Page } from '@playwright/test';
import { PNG } from 'pngjs';
import { settle } from './app';

const TYPES = [
  'noise/perlin2',
  'noise/perlin3',
  'noise/perlin3_periodic',
  'noise/perlin4',
  'noise/simplex2',
  'noise/simplex3',
  'noise/simplex4',
  'noise/value3',
  'noise/cellular3',
  'fractal/fbm',
  'fractal/turbulence',
  'fractal/ridged',
];
const SIGNED = new Set(TYPES.slice(0, 8).concat('fractal/fbm'));
const id = (type: string) => type.replace(/\W/g, '_');

async function loadFresh(page: Page, preview?: 'raw'): Promise<void> {
  await page.evaluate(
    ({ types, preview }) => {
      const nodes = types.map((type: string, i: number) => ({
        id: type.replace(/\W/g, '_'),
        type,
        position: [(i % 4) * 260, Math.floor(i / 4) * 420],
        params: {},
        ...(preview ? { preview } : {}),
      }));
      (window as any).__texgraph.editor.load({ format: 'texgraph/1', nodes, edges: [], groups: {} });
    },
    { types: TYPES, preview },
  );
  await page.waitForTimeout(100);
  await settle(page);
}

/** The grey levels (red channel, 0..1) of each node's preview in a screenshot, inset 3 px. */
async function previewPixels(page: Page, shot: Buffer): Promise<Map<string, number[]>> {
  const rects: [string, { x: number; y: number; w: number; h: number }][] = await page.evaluate((ids) => {
    const ed = (window as any).__texgraph.editor;
    const c = ed.camera;
    const r = ed.canvas.element.getBoundingClientRect();
    return ids.map((id: string) => {
      const p = ed.layouts.get(id).preview;
      const x = r.left + (p.x - c.x) * c.zoom + c.width / 2;
      const y = r.top + (p.y - c.y) * c.zoom + c.height / 2;
      return [id, { x, y, w: p.w * c.zoom, h: p.h * c.zoom }];
    });
  }, TYPES.map(id));
  const png = PNG.sync.read(shot);
  const scale = png.width / (page.viewportSize()?.width ?? png.width);
  const out = new Map<string, number[]>();
  for (const [node, r] of rects) {
    const values: number[] = [];
    for (let y = Math.ceil((r.y + 3) * scale); y < (r.y + r.h - 3) * scale; y++)
      for (let x = Math.ceil((r.x + 3) * scale); x < (r.x + r.w - 3) * scale; x++)
        values.push(png.data[(y * png.width + x) * 4] / 255);
    out.set(node, values);
  }
  return out;
}

const mean = (a: number[]) => a.reduce((s, v) => s + v, 0) / a.length;
const std = (a: number[]) => Math.sqrt(mean(a.map((v) => (v - mean(a)) ** 2)));

test('a fresh node of each noise type shows a clear pattern at the zoom that frames them', async ({ page }) => {
  test.setTimeout(180_000);
  await page.setViewportSize({ width: 1440, height: 900 });
  await page.goto('/');
  await settle(page);
  await loadFresh(page);
  const shot = await page.screenshot({ path: test.info().outputPath('fresh-noise.png') });
  const zoom: number = await page.evaluate(() => (window as any).__texgraph.editor.camera.zoom);
  const pixels = await previewPixels(page, shot);
  for (const type of TYPES) {
    const v = pixels.get(id(type))!;
    const what = `${type} at zoom ${zoom.toFixed(2)}: mean ${mean(v).toFixed(3)}, std ${std(v).toFixed(3)} over ${v.length} px`;
    expect(v.length, what).toBeGreaterThan(1000);
    expect(std(v), what).toBeGreaterThan(0.06);
    expect(v.filter((x) => x < 0.02).length, what).toBeLessThan(v.length * 0.05);
    if (SIGNED.has(type)) {
      expect(mean(v), what).toBeGreaterThan(0.3);
      expect(mean(v), what).toBeLessThan(0.7);
    }
  }
  const marks: Record<string, unknown> = await page.evaluate((ids) => {
    const previews = (window as any).__texgraph.app.previews;
    return Object.fromEntries(ids.map((id: string) => [id, previews.get(`|${id}`)?.range ?? null]));
  }, TYPES.map(id));
  for (const type of TYPES)
    expect(marks[id(type)], `${type}: the range its picture is mapped from`).toEqual(
      SIGNED.has(type) ? [-1, 1] : type === 'fractal/ridged' ? [0, 2] : null,
    );
});

test("the 'raw' preview mode shows a signed noise's values as they are: its negative half black", async ({ page }) => {
  test.setTimeout(180_000);
  await page.setViewportSize({ width: 1440, height: 900 });
  await page.goto('/');
  await settle(page);
  await loadFresh(page, 'raw');
  const pixels = await previewPixels(page, await page.screenshot());
  const v = pixels.get(id('noise/perlin3'))!;
  const black = v.filter((x) => x < 0.02).length / v.length;
  expect(black).toBeGreaterThan(0.3);
  expect(black).toBeLessThan(0.7);
});

test('the inspector shows an unconnected p as the texture position the node reads', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  await loadFresh(page);
  await page.evaluate(() => (window as any).__texgraph.editor.setSelection(['noise_perlin3'], 'noise_perlin3'));
  const row = page.locator('.tg-inspector .tg-insp-implicit');
  await expect(row).toHaveText('texture position (while unconnected)');
  await expect(page.locator('.tg-inspector .tg-insp-vector')).toHaveCount(0);
});
