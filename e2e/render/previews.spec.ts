/** Per-node previews in Chromium (WebGL2 on SwiftShader): pixels read back from the images the editor draws. */
import { expect, test, type Page } from '@playwright/test';
import { BROKEN, SWIZZLE, codeDoc, colorDoc, floatDoc, positionDoc } from './docs';
import { openHarness } from './openHarness';
import { at, byte, maxError } from './pixels';

const key = (node: string) => `|${node}`;
const req = (node: string, mode: 'slice' | 'sphere' | 'plot' = 'slice', size = 64) => ({
  key: key(node),
  path: [],
  node,
  size,
  mode,
});

/**
 * Texture position at pixel (x, y counting up from the bottom) of a 64-pixel node preview:
 * a node other than the output shows [-1.5, 2.5]^2 at z = 0.3 (render/preview/previewDisplay.ts).
 */
const nodeX = (x: number) => -1.5 + (4 * (x + 0.5)) / 64;
const nodeY = (y: number) => -1.5 + 4 * (1 - (y + 0.5) / 64);
const NODE_Z = 0.3;

async function open(page: Page) {
  await openHarness(page);
  return page.evaluate(() => window.harness.setup());
}

test("renders texture position as colour: the output's preview (u, 1 - v, 0), a node's its 4 x 4 slice at z = 0.3", async ({
  page,
}) => {
  const info = await open(page);
  expect(info.floatTargets).toBe(true);
  await page.evaluate((doc) => window.harness.setDocument(doc), positionDoc());
  await page.evaluate((r) => window.harness.show(r), [req('p'), req('out')]);
  await page.evaluate(() => window.harness.idle());
  for (const node of ['p', 'out']) {
    const image = (await page.evaluate((k) => window.harness.image(k), key(node)))!;
    expect(image.width).toBe(64);
    expect(image.version).toBe(1);
    expect(image.stale).toBe(false);
    // Pixel centres: x = (i + 0.5) / 64, y counts up from the bottom row.
    const err =
      node === 'out'
        ? maxError(image, (x, y) => [byte((x + 0.5) / 64), byte(1 - (y + 0.5) / 64), 0, 255])
        : maxError(image, (x, y) => [byte(nodeX(x)), byte(nodeY(y)), byte(NODE_Z), 255]);
    expect(err).toBeLessThanOrEqual(2);
  }
});

test('a parameter edit changes the pixels with no compile and no link', async ({ page }) => {
  await open(page);
  await page.evaluate((doc) => window.harness.setDocument(doc), floatDoc(0.25));
  await page.evaluate((r) => window.harness.show(r), [req('f'), req('out')]);
  await page.evaluate(() => window.harness.idle());
  const before = await page.evaluate(() => window.harness.stats());
  const first = (await page.evaluate((k) => window.harness.image(k), key('out')))!;
  expect(at(first, 10, 10)).toEqual([64, 64, 64, 255]);
  for (const v of [0.4, 0.6, 0.75]) {
    await page.evaluate((doc) => window.harness.setDocument(doc), floatDoc(v));
    await page.evaluate(() => window.harness.idle());
  }
  const after = await page.evaluate(() => window.harness.stats());
  const image = (await page.evaluate((k) => window.harness.image(k), key('out')))!;
  expect(at(image, 10, 10)).toEqual([191, 191, 191, 255]);
  expect(image.version).toBe(first.version + 3);
  expect(after.device.programLinks - before.device.programLinks).toBe(0);
  expect(after.device.shaderCompiles - before.device.shaderCompiles).toBe(0);
  expect(after.device.draws).toBeGreaterThan(before.device.draws);
});

test('a broken code node keeps the last image, reports the error on the node, and recovers', async ({ page }) => {
  await open(page);
  await page.evaluate((doc) => window.harness.setDocument(doc), codeDoc(SWIZZLE));
  await page.evaluate((r) => window.harness.show(r), [req('p'), req('k'), req('out')]);
  await page.evaluate(() => window.harness.idle());
  const good = (await page.evaluate((k) => window.harness.image(k), key('k')))!;
  // zyx of the node slice's position: blue = x, green = y, red = z.
  expect(maxError(good, (x, y) => [byte(NODE_Z), byte(nodeY(y)), byte(nodeX(x)), 255])).toBeLessThanOrEqual(2);
  const position = (await page.evaluate((k) => window.harness.image(k), key('p')))!;

  await page.evaluate((doc) => window.harness.setDocument(doc), codeDoc(BROKEN));
  await page.evaluate(() => window.harness.idle());
  const broken = (await page.evaluate((k) => window.harness.image(k), key('k')))!;
  expect(broken.version).toBe(good.version);
  expect(broken.pixels).toEqual(good.pixels);
  expect(broken.stale).toBe(true);
  expect(broken.diagnostics.length).toBeGreaterThan(0);
  expect(broken.diagnostics[0].node).toBe('k');
  expect(broken.diagnostics[0].line).toBe(2);
  const out = (await page.evaluate((k) => window.harness.image(k), key('out')))!;
  expect(out.diagnostics[0]?.node).toBe('k');
  // The upstream preview does not depend on k: untouched, no error.
  const p = (await page.evaluate((k) => window.harness.image(k), key('p')))!;
  expect(p.version).toBe(position.version);
  expect(p.diagnostics).toEqual([]);
  // The main preview keeps its picture too and reports the same node.
  const main = await page.evaluate(() => window.harness.mainState());
  expect(main.errors[0]?.node).toBe('k');

  await page.evaluate((doc) => window.harness.setDocument(doc), codeDoc(SWIZZLE));
  await page.evaluate(() => window.harness.idle());
  const fixed = (await page.evaluate((k) => window.harness.image(k), key('k')))!;
  expect(fixed.diagnostics).toEqual([]);
  expect(fixed.stale).toBe(false);
  expect(fixed.pixels).toEqual(good.pixels);
  expect((await page.evaluate(() => window.harness.mainState())).errors).toEqual([]);
});

test('recovers from a lost WebGL context (WEBGL_lose_context): previews re-render correctly', async ({ page }) => {
  await open(page);
  await page.evaluate((doc) => window.harness.setDocument(doc), positionDoc());
  await page.evaluate((r) => window.harness.show(r), [req('p'), req('out', 'sphere')]);
  await page.evaluate(() => window.harness.idle());
  const before = (await page.evaluate((k) => window.harness.image(k), key('p')))!;
  const sphereBefore = (await page.evaluate((k) => window.harness.image(k), key('out')))!;
  await page.evaluate(() => window.harness.loseContext('previews'));
  // While lost, the cached image is still there to draw.
  const during = (await page.evaluate((k) => window.harness.image(k), key('p')))!;
  expect(during.pixels).toEqual(before.pixels);
  const links = (await page.evaluate(() => window.harness.stats())).device.programLinks;
  await page.evaluate(() => window.harness.restoreContext('previews'));
  await page.evaluate(() => window.harness.idle());
  const after = (await page.evaluate((k) => window.harness.image(k), key('p')))!;
  const sphereAfter = (await page.evaluate((k) => window.harness.image(k), key('out')))!;
  expect(after.version).toBe(before.version + 1);
  expect(maxError(after, (x, y) => [byte(nodeX(x)), byte(nodeY(y)), byte(NODE_Z), 255])).toBeLessThanOrEqual(2);
  expect(sphereAfter.version).toBe(sphereBefore.version + 1);
  expect(sphereAfter.pixels).toEqual(sphereBefore.pixels);
  // The programs were rebuilt from their kept sources.
  expect((await page.evaluate(() => window.harness.stats())).device.programLinks).toBeGreaterThan(links);
});

test('valueAt reads unclamped values from a float target', async ({ page }) => {
  await open(page);
  await page.evaluate((doc) => window.harness.setDocument(doc), floatDoc(3.5));
  await page.evaluate((r) => window.harness.show(r), [req('f')]);
  await page.evaluate(() => window.harness.idle());
  expect(await page.evaluate((k) => window.harness.valueAt(k, 0.5, 0.5), key('f'))).toEqual([3.5]);
  await page.evaluate((doc) => window.harness.setDocument(doc), positionDoc());
  await page.evaluate((r) => window.harness.show(r), [req('p')]);
  await page.evaluate(() => window.harness.idle());
  const v = (await page.evaluate((k) => window.harness.valueAt(k, 0.25, 0.25), key('p')))!;
  // Pixel (16, 16 from the top) of 64, in the node slice: unclamped, x below 0.
  expect(v).toHaveLength(3);
  expect(v[0]).toBeCloseTo(nodeX(16), 5);
  expect(v[1]).toBeCloseTo(nodeY(16), 5);
  expect(v[2]).toBeCloseTo(NODE_Z, 6);
});

test('sphere mode lights a solid-colour sphere on a transparent background; plot mode draws the curve', async ({
  page,
}) => {
  await open(page);
  await page.evaluate((doc) => window.harness.setDocument(doc), colorDoc([1, 0.5, 0.25, 1]));
  await page.evaluate((r) => window.harness.show(r), [req('c', 'sphere')]);
  await page.evaluate(() => window.harness.idle());
  const sphere = (await page.evaluate((k) => window.harness.image(k), key('c')))!;
  expect(at(sphere, 0, 0)[3]).toBe(0);
  expect(at(sphere, 63, 63)[3]).toBe(0);
  const centre = at(sphere, 32, 32);
  expect(centre[3]).toBe(255);
  // Lit: between the ambient floor (0.45) and full colour, hue kept (r : g : b = 4 : 2 : 1).
  expect(centre[0]).toBeGreaterThanOrEqual(byte(0.45) - 1);
  expect(centre[0]).toBeLessThanOrEqual(255);
  expect(centre[1] / centre[0]).toBeCloseTo(0.5, 1);
  expect(centre[2] / centre[0]).toBeCloseTo(0.25, 1);

  await page.evaluate((doc) => window.harness.setDocument(doc), positionDoc());
  await page.evaluate(
    (r) => window.harness.show(r),
    [{ key: '|p:x', path: [], node: 'p', port: 'x', size: 64, mode: 'plot' as const }],
  );
  await page.evaluate(() => window.harness.idle());
  const plot = (await page.evaluate((k) => window.harness.image(k), '|p:x'))!;
  // The plot of x over x is the diagonal: at column c the curve sits at row margin + (1 - t) * (63 - 2 margin),
  // t = c / 63 where the range widens to the slice's x from the first to the last pixel centre.
  for (const c of [4, 20, 40, 60]) {
    const row = Math.round(4 + (1 - c / 63) * (63 - 8));
    expect(at(plot, c, row).slice(0, 3)).toEqual([240, 240, 240]);
  }
});
