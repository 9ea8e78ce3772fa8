/**
 * The inspector fits its column at common window widths: every control of every marble
 * node, a group node's interface and an open colour picker end inside the panel (nothing
 * cut off on the right, no horizontal scrolling). Screenshots of each width for a look.
 */
import { expect, test, type Page } from '@playwright/test';
import { settle } from './app';

/**
 * Elements of the side column (main preview and inspector) whose right edge passes the
 * column's right edge or the window's, and sideways scrolling of the column or the page.
 */
async function overflowing(page: Page, root = 'body'): Promise<string[]> {
  return page.evaluate((root) => {
    const host = document.querySelector<HTMLElement>(root)!;
    const side = host.querySelector<HTMLElement>('.tg-side')!;
    const inspector = side.querySelector<HTMLElement>('.tg-inspector')!;
    const right = Math.min(side.getBoundingClientRect().right, host.getBoundingClientRect().right, innerWidth);
    const out: string[] = [];
    if (document.documentElement.scrollWidth > innerWidth)
      out.push(`the page scrolls sideways: ${document.documentElement.scrollWidth} > ${innerWidth}`);
    if (inspector.scrollWidth > inspector.clientWidth + 1)
      out.push(`the inspector scrolls sideways: ${inspector.scrollWidth} > ${inspector.clientWidth}`);
    for (const e of side.querySelectorAll<HTMLElement>('*')) {
      const b = e.getBoundingClientRect();
      if (b.width > 0 && b.right > right + 0.5)
        out.push(
          `${e.tagName.toLowerCase()}.${e.className} "${(e.textContent ?? '').slice(0, 20)}" ends at ${b.right.toFixed(1)} > ${right.toFixed(1)}`,
        );
    }
    return out;
  }, root);
}

async function select(page: Page, id: string): Promise<void> {
  await page.evaluate((id) => (window as any).__texgraph.editor.setSelection([id], id), id);
  await page.waitForTimeout(50);
}

for (const width of [1280, 1440, 1920]) {
  test(`the inspector fits its column at ${width} px`, async ({ page }) => {
    test.setTimeout(180_000);
    await page.setViewportSize({ width, height: 900 });
    await page.goto('/');
    await settle(page);
    const ids: string[] = await page.evaluate(() =>
      (window as any).__texgraph.editor.doc.nodes.map((n: { id: string }) => n.id),
    );
    const problems: string[] = [];
    for (const id of ids) {
      await select(page, id);
      for (const p of await overflowing(page)) problems.push(`${id}: ${p}`);
      if (id === 'ramp' || id === 'rotate')
        await page.screenshot({ path: test.info().outputPath(`inspector-${width}-${id}.png`) });
    }
    // an open colour picker (the ramp's stop colour or a colour parameter)
    await select(page, 'ramp');
    const swatch = page.locator('.tg-inspector .tg-swatch').first();
    if (await swatch.count()) {
      await swatch.click();
      for (const p of await overflowing(page)) problems.push(`colour picker: ${p}`);
    }
    // a group node: its name, actions and interface rows
    await page.evaluate(() => {
      const ed = (window as any).__texgraph.editor;
      ed.setSelection(['scale', 'rotate', 'turbulence'], 'turbulence');
      ed.groups.groupSelection();
    });
    await settle(page);
    const group: string = await page.evaluate(
      () => (window as any).__texgraph.editor.doc.nodes.find((n: { type: string }) => n.type === 'group').id,
    );
    await select(page, group);
    for (const p of await overflowing(page)) problems.push(`group: ${p}`);
    await page.screenshot({ path: test.info().outputPath(`inspector-${width}-group.png`) });
    expect(problems).toEqual([]);
  });
}

test("the embedded editor's side column fits a narrow host", async ({ page }) => {
  test.setTimeout(180_000);
  await page.setViewportSize({ width: 1000, height: 800 });
  await page.goto('/test/api/pages/editor.html');
  await page.waitForFunction(() => (window as any).texgraphReady === true);
  const problems: string[] = [];
  for (const width of [560, 760]) {
    await page.evaluate((width) => {
      document.querySelector('#narrow')?.remove();
      (window as any).narrow?.destroy();
      const host = document.createElement('div');
      host.id = 'narrow';
      host.style.cssText = `width: ${width}px; height: 560px`;
      document.body.prepend(host);
      const ed = (window as any).texgraph.createEditor(host);
      (window as any).narrow = ed;
      // the inner editor, to select the node with the most controls (the colour ramp)
      const inner = ed.editor;
      const ramp = inner.doc.nodes.find((n: { type: string }) => n.type === 'color/ramp') ?? inner.doc.nodes[0];
      inner.setSelection([ramp.id], ramp.id);
    }, width);
    await page.waitForTimeout(500);
    for (const p of await overflowing(page, '#narrow')) problems.push(`${width} px host: ${p}`);
    await page.locator('#narrow').screenshot({ path: test.info().outputPath(`embed-${width}.png`) });
  }
  expect(problems).toEqual([]);
});
