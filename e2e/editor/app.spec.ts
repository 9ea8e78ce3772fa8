/** The app around the editor: a bad file keeps the graph and says why, share links, copy/paste, the wire-drop palette, help. */
import { expect, test } from '@playwright/test';
import { docJson, drag, openShareLink, settle, socket } from './app';

test.use({ viewport: { width: 1440, height: 900 }, permissions: ['clipboard-read', 'clipboard-write'] });

test('a file that fails to parse shows why (with JSON paths) and leaves the graph untouched', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  const before = await docJson(page);
  const opened = page.evaluate(() =>
    (window as any).__texgraph.app.openText(
      JSON.stringify({
        format: 'texgraph/1',
        nodes: [{ id: 'a', type: 'noise/perlin3', position: ['x', 0], params: {} }],
        edges: [],
        groups: {},
      }),
      'broken.json',
    ),
  );
  const dialog = page.locator('.tg-dialog');
  await expect(dialog).toBeVisible();
  await expect(dialog).toContainText('broken.json could not be opened');
  await expect(dialog.locator('.tg-diagnostics code').first()).toContainText('nodes[0]');
  await dialog.locator('button', { hasText: 'Close' }).click();
  expect(await opened).toBe(false);
  expect(await docJson(page)).toBe(before);
});

test('a share link carries the whole graph', async ({ page, context }) => {
  await page.goto('/');
  await settle(page);
  const doc = await docJson(page);
  const other = await openShareLink(page, context);
  expect(await docJson(other)).toBe(doc);
});

test('copy and paste nodes through the clipboard; a wire dropped in empty space offers compatible nodes and connects', async ({
  page,
}) => {
  await page.goto('/');
  await settle(page);
  const n = await page.evaluate(() => (window as any).__texgraph.editor.doc.nodes.length);
  const ramp = await page.evaluate(
    () => (window as any).__texgraph.editor.doc.nodes.find((x: any) => x.type === 'color/ramp').id,
  );
  await page.evaluate((id) => (window as any).__texgraph.editor.setSelection([id], id), ramp);
  await page.locator('.tg-graph-canvas').focus();
  await page.keyboard.press('Control+C');
  await expect.poll(() => page.evaluate(() => navigator.clipboard.readText())).toContain('texgraph/clipboard');
  await page.mouse.move(300, 800);
  await page.keyboard.press('Control+V');
  await expect.poll(() => page.evaluate(() => (window as any).__texgraph.editor.doc.nodes.length)).toBe(n + 1);

  // drag from the position output into empty space: the palette lists only nodes taking a vec3
  const position = await page.evaluate(
    () => (window as any).__texgraph.editor.doc.nodes.find((x: any) => x.type === 'input/position').id,
  );
  const from = await socket(page, position, 'out', 'out');
  await drag(page, from, { x: from.x + 60, y: from.y + 420 });
  const palette = page.locator('.tg-palette');
  await expect(palette).toBeVisible();
  await expect(palette.locator('.tg-palette-filter')).toContainText('vec3');
  await page.keyboard.type('perlin');
  await page.keyboard.press('Enter');
  const edge = await page.evaluate((pos) => {
    const ed = (window as any).__texgraph.editor;
    const id = ed.active;
    return ed.doc.edges.some((e: any) => e.from.node === pos && e.to.node === id)
      ? ed.doc.nodes.find((x: any) => x.id === id).type
      : null;
  }, position);
  expect(edge).toBe('noise/perlin3');
  // one undo removes the node and its wire together
  await page.keyboard.press('Control+Z');
  await expect.poll(() => page.evaluate(() => (window as any).__texgraph.editor.doc.nodes.length)).toBe(n + 1);
});

test('? shows the keyboard shortcuts', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  await page.locator('.tg-graph-canvas').focus();
  await page.keyboard.press('?');
  await expect(page.locator('.tg-help')).toBeVisible();
  await expect(page.locator('.tg-help')).toContainText('Shift A');
  await page.keyboard.press('Escape');
  await expect(page.locator('.tg-help')).toBeHidden();
});

test('the palette stays inside the window as its list and description change', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  const canvas = page.locator('.tg-graph-canvas');
  const box = (await canvas.boundingBox())!;
  await canvas.focus();
  // opened near the bottom, on a short description; the node typed for has a long one
  await page.mouse.move(box.x + box.width / 2, box.y + box.height - 250);
  await page.keyboard.press('Shift+A');
  const palette = page.locator('.tg-palette');
  await expect(palette).toBeVisible();
  await page.keyboard.type('manhattan');
  await expect(palette.locator('.tg-palette-item')).toHaveCount(1);
  const inside = await palette.evaluate((el) => {
    const r = el.getBoundingClientRect(),
      p = (el as HTMLElement).offsetParent!.getBoundingClientRect();
    return { bottom: r.bottom, limit: p.bottom, desc: el.querySelector('.tg-palette-desc')!.textContent };
  });
  expect(inside.desc).toContain('Manhattan');
  expect(inside.bottom).toBeLessThanOrEqual(inside.limit);
  await page.keyboard.press('Escape');
});
