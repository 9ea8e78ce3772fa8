/**
 * A node's errors follow the document, not what happens to be on screen: break a code
 * node's GLSL while zoomed into it, zoom out (the nodes downstream compile the broken
 * code and fail too) and back in, fix it: the node's red border, the squiggle, the error
 * box and the status bar's error count all go, though the downstream previews are off
 * screen and have not rendered again.
 */
import { expect, test, type Page } from '@playwright/test';
import { nodePart, settle } from './app';

test.use({ viewport: { width: 1440, height: 900 }, screenshot: 'only-on-failure' });

const NODE = 'stripes';

/** The node's errors as the canvas draws them (red border, error box) and how many the status bar counts. */
async function shown(page: Page): Promise<{ node: number; all: number; zoom: number }> {
  return page.evaluate((id) => {
    const ed = (window as any).__texgraph.editor;
    return { node: ed.errorsOf(id).length, all: ed.allErrors().length, zoom: ed.camera.zoom };
  }, NODE);
}

async function wheel(page: Page, deltaY: number, steps: number): Promise<void> {
  for (let i = 0; i < steps; i++) {
    await page.mouse.wheel(0, deltaY);
    await page.waitForTimeout(80);
  }
  await settle(page);
}

test('a fixed GLSL error leaves the node, its code and the status bar after zooming out and back in', async ({
  page,
}) => {
  test.setTimeout(240_000);
  await page.goto('/');
  await settle(page);
  expect(await page.evaluate(() => (window as any).__texgraph.editor.doc.name)).toBe('Marble');

  // "sin(x + turbulence)" as code, zoomed in with the wheel over its code until it is editable (about 443%)
  await page.evaluate((id) => (window as any).__texgraph.editor.edits.convertToCode(id), NODE);
  await settle(page);
  const editable = page.locator(`.tg-code.editable[data-node="${NODE}"]`);
  for (let i = 0; i < 40 && ((await shown(page)).zoom < 4.4 || !(await editable.count())); i++) {
    const p = await nodePart(page, NODE, 'code', 0.5, 0.5);
    await page.mouse.move(p.x, p.y);
    await page.mouse.wheel(0, -120);
    await page.waitForTimeout(60);
  }
  await expect(editable).toBeVisible();
  await settle(page);
  expect((await shown(page)).zoom).toBeGreaterThan(4);
  expect(await shown(page)).toMatchObject({ node: 0, all: 0 });

  // delete the ';' at the end of the return line: a syntax error on that node
  const returnLine = editable.locator('.cm-line', { hasText: 'return' });
  await expect(returnLine).toHaveText(/;\s*$/);
  await returnLine.click();
  await page.keyboard.press('End');
  await page.keyboard.press('Backspace');
  await page.waitForTimeout(500); // the edit commits after a pause in typing
  await settle(page);
  await expect.poll(async () => (await shown(page)).node).toBeGreaterThan(0);
  await expect(editable.locator('.cm-lintRange-error')).toHaveCount(1);
  await expect(page.locator('.tg-stats')).toContainText('error');

  // wheel out 4 notches of a fast wheel (about 76%: the nodes downstream come on screen and fail too), then back in 4
  await wheel(page, 200, 4);
  expect((await shown(page)).zoom).toBeLessThan(1);
  await wheel(page, -200, 4);
  await expect(editable).toBeVisible();

  // type the ';' again: every sign of the error goes
  await editable.locator('.cm-line', { hasText: 'return' }).click();
  await page.keyboard.press('End');
  await page.keyboard.type(';');
  await page.waitForTimeout(500);
  await settle(page);
  await expect.poll(() => shown(page)).toMatchObject({ node: 0, all: 0 });
  await expect(editable.locator('.cm-lintRange-error')).toHaveCount(0);
  await expect(page.locator('.tg-stats')).not.toContainText('error');
  await expect(page.locator('.tg-main-error')).toBeHidden();
});
