/**
 * What a new user trips on in the first ten minutes on the Marble example, each as they
 * would meet it: the state after the interaction is what they expected.
 */
import { expect, test, type Page } from '@playwright/test';
import { nodePart, openExample, settle } from './app';

test.use({ viewport: { width: 1280, height: 800 }, screenshot: 'only-on-failure' });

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

test('right-click on empty canvas offers add node, paste, select all and frame all; a node menu has copy, duplicate and delete', async ({
  page,
}) => {
  await openExample(page, 'marble.json');
  const canvas = await page.locator('.tg-graph-canvas').boundingBox();
  // far below the marble's row of nodes: empty canvas
  const empty = { x: canvas!.x + 30, y: canvas!.y + canvas!.height - 30 };
  const menu = page.locator('.tg-canvas-menu');
  const commands = () =>
    menu
      .locator('[data-command]')
      .evaluateAll((els) =>
        els.map((e) => [(e as HTMLElement).dataset.command, e.querySelector('.label')!.textContent]),
      );
  await page.mouse.click(empty.x, empty.y, { button: 'right' });
  await expect(menu).toBeVisible();
  expect(await commands()).toEqual([
    ['add-node', 'Add node…'],
    ['paste', 'Paste'],
    ['select-all', 'Select all'],
    ['frame-all', 'Frame all'],
  ]);
  await menu.locator('[data-command=select-all]').click();
  await expect(menu).toBeHidden();
  expect(await page.evaluate(() => (window as any).__texgraph.editor.selection.size)).toBe(10);
  await page.mouse.click(empty.x, empty.y, { button: 'right' });
  await menu.locator('[data-command=add-node]').click();
  await expect(page.locator('.tg-palette')).toBeVisible();
  await page.keyboard.press('Escape');

  // a node's menu: Delete removes it (undo brings it back), Duplicate adds a copy
  const nodes = () => page.evaluate(() => (window as any).__texgraph.editor.doc.nodes.length as number);
  await page.mouse.click(empty.x, empty.y); // selects nothing: the menu acts on the node clicked
  expect(await page.evaluate(() => (window as any).__texgraph.editor.selection.size)).toBe(0);
  const header = await nodePart(page, 'ramp', 'preview');
  const nodeMenu = page.locator('.tg-node-menu[data-node=ramp]');
  await page.mouse.click(header.x, header.y, { button: 'right' });
  await nodeMenu.locator('[data-command=delete]').click();
  await expect.poll(nodes).toBe(9);
  expect(await page.evaluate(() => (window as any).__texgraph.editor.doc.nodes.some((n: any) => n.id === 'ramp'))).toBe(
    false,
  );
  await page.keyboard.press('Control+Z');
  await expect.poll(nodes).toBe(10);
  await page.mouse.click(header.x, header.y, { button: 'right' });
  await expect(nodeMenu.locator('[data-command=copy] .shortcut')).toHaveText(/^Ctrl.C$/);
  await nodeMenu.locator('[data-command=duplicate]').click();
  await expect.poll(nodes).toBe(11);

  // Shift+D (Blender): the copy follows the pointer, no button held, until a click places it
  const at = { x: empty.x + 200, y: empty.y - 120 };
  await page.mouse.move(at.x, at.y);
  await page.keyboard.press('Shift+D');
  await expect.poll(nodes).toBe(12);
  const copy = await page.evaluate(() => {
    const ed = (window as any).__texgraph.editor;
    const id = [...ed.selection][0] as string;
    return { id, pos: ed.doc.nodes.find((n: any) => n.id === id).position as number[], zoom: ed.camera.zoom as number };
  });
  await page.mouse.move(at.x + 60, at.y + 30, { steps: 4 });
  await page.mouse.click(at.x + 60, at.y + 30);
  const placed = () =>
    page.evaluate((id) => (window as any).__texgraph.editor.doc.nodes.find((n: any) => n.id === id).position, copy.id);
  const moved = await placed();
  expect(Math.abs(moved[0] - copy.pos[0] - 60 / copy.zoom)).toBeLessThan(1.5);
  expect(Math.abs(moved[1] - copy.pos[1] - 30 / copy.zoom)).toBeLessThan(1.5);
  // placed: moving on does not move it
  await page.mouse.move(at.x + 160, at.y + 80, { steps: 2 });
  expect(await placed()).toEqual(moved);
});
