/**
 * What a new user trips on in the first ten minutes on the Marble example, each as they
 * would meet it: the state after the interaction is what they expected.
 */
import { expect, test, type Page } from '@playwright/test';
import { settle } from './app';

test.use({ viewport: { width: 1280, height: 800 }, screenshot: 'only-on-failure' });

async function openExample(page: Page, file: string): Promise<void> {
  await page.goto('/');
  await settle(page);
  await page.evaluate(async (file) => {
    const tg = (window as any).__texgraph;
    await tg.app.openText(await (await fetch(`/examples/${file}`)).text(), file);
  }, file);
  await settle(page);
}

const viewPath = (page: Page) => page.evaluate(() => [...(window as any).__texgraph.editor.camera.path] as string[]);

async function animationDone(page: Page): Promise<void> {
  await page.waitForFunction(() => !(window as any).__texgraph.editor.view.animating);
}

/** Selects three marble nodes, groups them with Ctrl+G; returns the new group node's id. */
async function groupThree(page: Page): Promise<string> {
  await page.evaluate(() =>
    (window as any).__texgraph.editor.setSelection(['scale', 'rotate', 'turbulence'], 'turbulence'),
  );
  await page.locator('.tg-graph-canvas').focus();
  // the pointer away from every node: Tab must not depend on where it is
  await page.mouse.move(5, 400);
  await page.keyboard.press('Control+G');
  await expect(page.locator('.tg-text-entry')).toBeFocused();
  return page.evaluate(() => (window as any).__texgraph.editor.active as string);
}

test('Tab right after Ctrl+G enters the new group: from its name field, and with the group selected', async ({
  page,
}) => {
  await openExample(page, 'marble.json');
  const group = await groupThree(page);
  // the grouped nodes' old previews leave no "not a node of the graph" errors behind
  await settle(page);
  expect(await page.evaluate(() => (window as any).__texgraph.app.session.diagnostics.all())).toEqual([]);
  await expect(page.locator('.tg-status')).not.toContainText('error');
  // the inspector counts the grouped nodes, not the group's input and output nodes
  await expect(page.locator('.tg-inspector')).toContainText('3 nodes inside');
  await page.keyboard.type('warp');
  await page.keyboard.press('Tab');
  await animationDone(page);
  expect(await viewPath(page)).toEqual([group]);
  expect(await page.evaluate(() => (window as any).__texgraph.editor.doc.groups)).toMatchObject({
    [await page.evaluate((g) => (window as any).__texgraph.editor.doc.nodes.find((n: any) => n.id === g).group, group)]:
      { name: 'warp' },
  });

  // again, the name committed with Enter first: Tab enters the selected group
  await openExample(page, 'marble.json');
  const second = await groupThree(page);
  await page.keyboard.press('Enter');
  await expect(page.locator('.tg-text-entry')).toHaveCount(0);
  await page.mouse.move(5, 400);
  await page.keyboard.press('Tab');
  await animationDone(page);
  expect(await viewPath(page)).toEqual([second]);
  // and Tab inside, with the group still selected outside, leaves it
  await page.keyboard.press('Tab');
  await animationDone(page);
  expect(await viewPath(page)).toEqual([]);
});
