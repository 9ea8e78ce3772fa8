/** A real texture end to end: every node's preview and the displaced, lit main preview (and a screenshot to look at). */
import { expect, test } from '@playwright/test';
import { marbleDoc } from './docs';
import { openHarness } from './openHarness';
import { at, countUnlike } from './pixels';

test('the marble graph renders in every preview and on the displaced sphere', async ({ page }) => {
  await openHarness(page);
  await page.evaluate(() => window.harness.setup({ shared: true }));
  const doc = marbleDoc();
  await page.evaluate((d) => window.harness.setDocument(d), doc);
  const requests = doc.nodes.map((n) => ({
    key: `|${n.id}`,
    path: [],
    node: n.id,
    size: 96,
    mode: n.id === 'r' ? ('sphere' as const) : n.id === 'm' ? ('plot' as const) : ('slice' as const),
  }));
  await page.evaluate((r) => window.harness.show(r), requests);
  await page.evaluate(() => window.harness.idle());
  for (const r of requests) {
    const image = (await page.evaluate((k) => window.harness.image(k), r.key))!;
    expect(image.diagnostics, r.node).toEqual([]);
    expect(image.version, r.node).toBe(1);
    expect(image.width).toBe(128);
    // Not a flat colour: the texture has structure.
    expect(countUnlike(image, at(image, 64, 64), 3), r.node).toBeGreaterThan(150);
  }
  const main = await page.evaluate(() => window.harness.mainState());
  expect(main.errors).toEqual([]);
  const stats = await page.evaluate(() => window.harness.stats());
  // One program per preview target plus the main preview's.
  expect(stats.previews.cachedPrograms).toBe(requests.length);
  await page.screenshot({ path: 'test-results/e2e-render/showcase.png' });
});
