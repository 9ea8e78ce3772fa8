/** The main preview in Chromium: shapes, 2D view, displacement, camera, time and errors, checked on read-back pixels. */
import { expect, test, type Page } from '@playwright/test';
import { BROKEN, SWIZZLE, codeDoc, colorDoc, positionDoc, timeDoc } from './docs';
import { openHarness } from './openHarness';
import { at, byte, countUnlike, maxError } from './pixels';

async function open(page: Page, shared = false) {
  await openHarness(page);
  await page.evaluate((s) => window.harness.setup({ shared: s }), shared);
}
const settle = (page: Page) => page.evaluate(() => window.harness.idle());
const pixels = (page: Page) => page.evaluate(() => window.harness.mainPixels());

for (const shared of [false, true]) {
  test(`the 2D view shows texture position exactly${shared ? ' (device shared with the previews)' : ''}`, async ({
    page,
  }) => {
    await open(page, shared);
    await page.evaluate(() => window.harness.setShape('2d'));
    await page.evaluate((doc) => window.harness.setDocument(doc), positionDoc());
    await settle(page);
    const image = await pixels(page);
    expect(image.width).toBe(384);
    expect(image.height).toBe(384);
    expect(maxError(image, (x, y) => [byte((x + 0.5) / 384), byte(1 - (y + 0.5) / 384), 0, 255])).toBeLessThanOrEqual(
      2,
    );
  });
}

test('a lit sphere keeps the colour visible, with the background around it', async ({ page }) => {
  await open(page);
  await page.evaluate((doc) => window.harness.setDocument(doc), colorDoc([0.2, 0.6, 1, 1]));
  await settle(page);
  const image = await pixels(page);
  expect(at(image, 2, 2)).toEqual([byte(0.12), byte(0.12), byte(0.14), 255]);
  const centre = at(image, 192, 192);
  // Ambient 0.45 at least, so the texture is never hidden; hue kept (r : g : b = 1 : 3 : 5).
  expect(centre[2]).toBeGreaterThanOrEqual(byte(0.45) - 1);
  expect(centre[1] / centre[2]).toBeCloseTo(0.6, 1);
  expect(centre[0] / centre[2]).toBeCloseTo(0.2, 1);
});

test('displacement moves the surface along the normal; the amount is a uniform (0 links)', async ({ page }) => {
  await open(page);
  const bg = [byte(0.12), byte(0.12), byte(0.14), 255];
  await page.evaluate((doc) => window.harness.setDocument(doc), colorDoc([1, 1, 1, 1], 0));
  await settle(page);
  const flat = countUnlike(await pixels(page), bg);
  const links = (await page.evaluate(() => window.harness.stats())).main.programLinks;
  await page.evaluate((doc) => window.harness.setDocument(doc), colorDoc([1, 1, 1, 1], 0.3));
  await settle(page);
  const grown = countUnlike(await pixels(page), bg);
  expect((await page.evaluate(() => window.harness.stats())).main.programLinks).toBe(links);
  // A sphere of radius 1.3 instead of 1 covers about 1.3^2 = 1.69 times the pixels (perspective makes it a bit more).
  expect(grown / flat).toBeGreaterThan(1.55);
  expect(grown / flat).toBeLessThan(2.0);
});

test('every shape renders something different, and dragging orbits the camera', async ({ page }) => {
  await open(page);
  await page.evaluate((doc) => window.harness.setDocument(doc), positionDoc());
  const seen: string[] = [];
  for (const shape of ['sphere', 'cube', 'cylinder', 'plane'] as const) {
    await page.evaluate((s) => window.harness.setShape(s), shape);
    await settle(page);
    const image = await pixels(page);
    expect(countUnlike(image, [byte(0.12), byte(0.12), byte(0.14), 255])).toBeGreaterThan(5000);
    seen.push(image.pixels.join(','));
    await page.screenshot({ path: `test-results/e2e-render/main-${shape}.png` });
  }
  expect(new Set(seen).size).toBe(4);
  await page.evaluate(() => window.harness.setShape('sphere'));
  await settle(page);
  const before = await page.evaluate(() => window.harness.mainState());
  const box = (await page.locator('#main').boundingBox())!;
  await page.mouse.move(box.x + 100, box.y + 100);
  await page.mouse.down();
  await page.mouse.move(box.x + 180, box.y + 130, { steps: 4 });
  await page.mouse.up();
  await settle(page);
  const after = await page.evaluate(() => window.harness.mainState());
  expect(after.camera.yaw).toBeCloseTo(before.camera.yaw - 0.8, 5);
  expect(after.camera.pitch).toBeCloseTo(before.camera.pitch + 0.3, 5);
  await page.mouse.move(box.x + 192, box.y + 192);
  await page.mouse.wheel(0, 200);
  await settle(page);
  expect((await page.evaluate(() => window.harness.mainState())).camera.distance).toBeGreaterThan(
    after.camera.distance,
  );
});

test('time animates only graphs that read tg_time, and play/pause drive it', async ({ page }) => {
  await open(page);
  await page.evaluate(() => window.harness.setShape('2d'));
  await page.evaluate((doc) => window.harness.setDocument(doc), positionDoc());
  await settle(page);
  expect((await page.evaluate(() => window.harness.mainState())).animated).toBe(false);
  await page.evaluate((doc) => window.harness.setDocument(doc), timeDoc());
  await page.evaluate(() => window.harness.setMainTime(0.25));
  await settle(page);
  expect((await page.evaluate(() => window.harness.mainState())).animated).toBe(true);
  expect(at(await pixels(page), 100, 100)).toEqual([64, 64, 64, 255]);
  await page.evaluate(() => window.harness.setMainTime(0.75));
  await settle(page);
  expect(at(await pixels(page), 100, 100)).toEqual([191, 191, 191, 255]);
  await page.evaluate(() => window.harness.setMainTime(0));
  await page.evaluate(() => window.harness.play());
  await page.waitForTimeout(600);
  await page.evaluate(() => window.harness.pause());
  const state = await page.evaluate(() => window.harness.mainState());
  expect(state.time).toBeGreaterThan(0.2);
  await settle(page);
  const grey = at(await pixels(page), 100, 100)[0];
  expect(Math.abs(grey - byte(state.time))).toBeLessThanOrEqual(byte(0.1));
});

test('a GLSL error keeps the last good picture and names the node', async ({ page }) => {
  await open(page);
  await page.evaluate(() => window.harness.setShape('2d'));
  await page.evaluate((doc) => window.harness.setDocument(doc), codeDoc(SWIZZLE));
  await settle(page);
  const good = await pixels(page);
  await page.evaluate((doc) => window.harness.setDocument(doc), codeDoc(BROKEN));
  await settle(page);
  const state = await page.evaluate(() => window.harness.mainState());
  expect(state.errors[0]?.node).toBe('k');
  expect(state.errors[0]?.line).toBe(2);
  expect((await pixels(page)).pixels).toEqual(good.pixels);
  // A parameter-free fix brings it back.
  await page.evaluate((doc) => window.harness.setDocument(doc), codeDoc(SWIZZLE));
  await settle(page);
  expect((await page.evaluate(() => window.harness.mainState())).errors).toEqual([]);
});

test('a graph the compiler refuses while an earlier one is still linking keeps its error and the last good picture', async ({
  page,
}) => {
  await open(page);
  await page.evaluate(() => window.harness.setShape('2d'));
  await page.evaluate((doc) => window.harness.setDocument(doc), codeDoc(SWIZZLE));
  await settle(page);
  const good = await pixels(page);
  // The second graph's program starts linking in the frame its document arrives; the third
  // (an undeclared name: refused by the compiler, before any GLSL) arrives in that same frame.
  const linking = codeDoc('vec3 swizzle(vec3 p) {\n  return p.yzx;\n}');
  const refused = codeDoc('vec3 swizzle(vec3 p) {\n  return q;\n}');
  await page.evaluate(
    ([b, c]) =>
      new Promise<void>((resolve) => {
        window.harness.setDocument(b);
        requestAnimationFrame(() => {
          window.harness.setDocument(c);
          resolve();
        });
      }),
    [linking, refused] as const,
  );
  await settle(page);
  const state = await page.evaluate(() => window.harness.mainState());
  expect(state.errors.length).toBeGreaterThan(0);
  expect(state.errors[0]?.node).toBe('k');
  expect((await pixels(page)).pixels).toEqual(good.pixels);
});

test('the main preview survives a lost context', async ({ page }) => {
  await open(page);
  await page.evaluate(() => window.harness.setShape('2d'));
  await page.evaluate((doc) => window.harness.setDocument(doc), positionDoc());
  await settle(page);
  const before = await pixels(page);
  await page.evaluate(() => window.harness.loseContext('main'));
  await page.evaluate(() => window.harness.restoreContext('main'));
  await settle(page);
  const after = await pixels(page);
  expect(maxError(after, (x, y) => [byte((x + 0.5) / 384), byte(1 - (y + 0.5) / 384), 0, 255])).toBeLessThanOrEqual(2);
  expect(after.pixels).toEqual(before.pixels);
});
