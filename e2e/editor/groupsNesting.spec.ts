/**
 * Groups in depth: a group inside a group, entered and left with Tab (animated) and the
 * breadcrumb, an inner node's code edited in place two levels down; work inside a group
 * (copy/paste, undo/redo, promoting a parameter, editing the interface); the view inside
 * a group kept by reload and by share links; ungroup restoring the graph; My nodes
 * exported to a file and imported into a fresh browser profile.
 */
import { expect, test, type Page } from '@playwright/test';
import { drag, mainPixels, openExample, openShareLink, settle, stats } from './app';
import { maxDifference, menu, partAt, view } from './groupsHelpers';

test.use({
  viewport: { width: 1440, height: 900 },
  permissions: ['clipboard-read', 'clipboard-write'],
  screenshot: 'only-on-failure',
});

const SHOTS = 'test-results/groups';

async function animationDone(page: Page): Promise<void> {
  await page.waitForFunction(() => !(window as any).__texgraph.editor.view.animating);
  await settle(page);
}

/** Tab with the pointer over a point; waits for the zoom to finish. */
async function tabAt(page: Page, at: { x: number; y: number }): Promise<void> {
  await page.mouse.move(at.x, at.y);
  await page.keyboard.press('Tab');
  await animationDone(page);
}

async function crumbs(page: Page): Promise<string[]> {
  return page.locator('.tg-breadcrumb .tg-crumb').allTextContents();
}

test('a group in a group: Tab in and out, the breadcrumb, code two levels down', async ({ page }) => {
  test.setTimeout(300_000);
  await openExample(page, 'group-turbulence.json');
  const before = await mainPixels(page);
  // into the turbulence group with Tab: an animated zoom (several frames on the way)
  const frames0 = await page.evaluate(() => (window as any).__texgraph.editor.canvas.frames);
  await page.mouse.move(...(Object.values(await partAt(page, [], 'turbulence', 'header')) as [number, number]));
  await page.keyboard.press('Tab');
  await page.waitForTimeout(120);
  const midway = await view(page);
  await animationDone(page);
  expect((await view(page)).path).toEqual(['turbulence']);
  expect(await page.evaluate(() => (window as any).__texgraph.editor.canvas.frames)).toBeGreaterThan(frames0 + 5);
  expect(midway.path.length === 0 || midway.zoom < (await view(page)).zoom).toBe(true);
  expect(await crumbs(page)).toEqual(['Group: turbulence from noise nodes', '▣ Turbulence group']);

  // group the first octave inside it: a group nested in a group
  await page.evaluate(() =>
    (window as any).__texgraph.editor.setSelection(['scale1', 'noise1', 'abs1', 'weight1'], 'weight1', ['turbulence']),
  );
  await page.keyboard.press('Control+G');
  await page.locator('.tg-text-entry').fill('octave 1');
  await page.keyboard.press('Enter');
  await settle(page);
  const octave = await page.evaluate(() => (window as any).__texgraph.editor.active as string);
  expect(
    await page.evaluate(() =>
      Object.values((window as any).__texgraph.editor.doc.groups)
        .map((g: any) => g.name)
        .sort(),
    ),
  ).toEqual(['Turbulence', 'octave 1']);
  expect(maxDifference(before, await mainPixels(page)), 'nesting changes no pixel').toBe(0);
  await page.screenshot({ path: `${SHOTS}/nest-1-inside-turbulence.png` });

  // Tab over the nested group: two levels down, and the breadcrumb says so
  await tabAt(page, await partAt(page, ['turbulence'], octave, 'header'));
  expect((await view(page)).path).toEqual(['turbulence', octave]);
  expect(await crumbs(page)).toEqual(['Group: turbulence from noise nodes', '▣ Turbulence group', '▣ octave 1']);
  await page.screenshot({ path: `${SHOTS}/nest-2-inside-octave.png` });

  // zoom with the wheel into the noise's code: the editor mounts for the node two levels down
  const path = ['turbulence', octave];
  const codeEditor = page.locator(`.tg-code[data-node="abs1"][data-path="turbulence/${octave}"]`);
  for (let i = 0; i < 40 && !(await codeEditor.count()); i++) {
    const p = await partAt(page, path, 'abs1', 'code', 0.5, 0.4);
    await page.mouse.move(p.x, p.y);
    await page.mouse.wheel(0, -120);
    await page.waitForTimeout(60);
  }
  await expect(codeEditor).toBeVisible();
  await expect(codeEditor).toContainText('abs');
  await page.screenshot({ path: `${SHOTS}/nest-3-code-two-deep.png` });

  // the breadcrumb's first crumb zooms all the way out
  await page.locator('.tg-breadcrumb .tg-crumb').first().click();
  await animationDone(page);
  expect((await view(page)).path).toEqual([]);
  await page.screenshot({ path: `${SHOTS}/nest-4-back-at-root.png` });
  // and Tab over nothing at the root, nothing selected, says what Tab does (with a group
  // selected, Tab enters it: see firstMinutes.spec.ts)
  await page.evaluate(() => (window as any).__texgraph.editor.setSelection([]));
  await tabAt(page, { x: 40, y: 860 });
  await expect(page.locator('.tg-status-text')).toContainText('Tab enters a group');
});

test('inside a group: copy/paste, undo/redo, promote a parameter, edit the interface; reload and share links keep the view', async ({
  page,
  context,
}) => {
  test.setTimeout(300_000);
  await openExample(page, 'group-turbulence.json');
  await tabAt(page, await partAt(page, [], 'turbulence', 'header'));
  const inside = ['turbulence'];
  const innerCount = () => page.evaluate(() => (window as any).__texgraph.editor.doc.groups.turbulence.nodes.length);
  const n0 = await innerCount();

  // copy an inner node, paste it in the group's own canvas (under the pointer), undo, redo
  const header = await partAt(page, inside, 'weight2', 'header', 0.3, 0.5);
  await page.mouse.click(header.x, header.y);
  expect(
    await page.evaluate(() => [
      (window as any).__texgraph.editor.active,
      (window as any).__texgraph.editor.selectionPath,
    ]),
  ).toEqual(['weight2', inside]);
  await page.keyboard.press('Control+C');
  const empty = await page.evaluate(() => {
    const ed = (window as any).__texgraph.editor;
    const r = ed.screenRectOf({ x: 1300, y: 600, w: 0, h: 0 }, ['turbulence']);
    const c = ed.canvas.element.getBoundingClientRect();
    return { x: c.left + r.x, y: c.top + r.y };
  });
  await page.mouse.move(empty.x, empty.y);
  await page.keyboard.press('Control+V');
  await expect.poll(innerCount).toBe(n0 + 1);
  expect(await page.evaluate(() => (window as any).__texgraph.editor.doc.nodes.length)).toBe(6);
  await page.keyboard.press('Control+Z');
  await expect.poll(innerCount).toBe(n0);
  await page.keyboard.press('Control+Shift+Z');
  await expect.poll(innerCount).toBe(n0 + 1);
  await page.keyboard.press('Control+Z');
  await expect.poll(innerCount).toBe(n0);

  // promote the second octave's weight: a parameter of the group, per group node (selected by
  // a click elsewhere on its header: at the same spot within 350 ms it would be a double-click, a rename)
  const again = await partAt(page, inside, 'weight2', 'header', 0.7, 0.5);
  await page.mouse.click(again.x, again.y);
  await page.locator('.tg-inspector [data-promote=b]').click();
  await expect
    .poll(() =>
      page.evaluate(() => (window as any).__texgraph.editor.doc.groups.turbulence.inputs.map((p: any) => p.name)),
    )
    .toEqual(['p', 'b']);
  // out with Tab: the group node shows it as a widget; setting it is a uniform, no link
  await tabAt(page, { x: 30, y: 860 });
  expect((await view(page)).path).toEqual([]);
  const layout = await page.evaluate(() =>
    (window as any).__texgraph.editor.layouts.get('turbulence').widgets.map((w: any) => `${w.param}:${w.kind}`),
  );
  expect(layout).toContain('b:slider');
  const pixels = await mainPixels(page);
  const links = (await stats(page)).programLinks;
  await page.evaluate(() => (window as any).__texgraph.editor.edits.setParam('turbulence', 'b', 2, []));
  await settle(page);
  expect(maxDifference(pixels, await mainPixels(page))).toBeGreaterThan(20);
  expect((await stats(page)).programLinks).toBe(links);

  // the interface in the inspector: rename an input (its wire follows), add and remove an output
  const groupHeader = await partAt(page, [], 'turbulence', 'header', 0.3, 0.5);
  await page.mouse.click(groupHeader.x, groupHeader.y);
  const rename = page.locator('.tg-insp-ports[data-side=input] .tg-insp-port[data-port=p] input');
  await rename.fill('position');
  await rename.press('Enter');
  await expect
    .poll(() =>
      page.evaluate(
        () => (window as any).__texgraph.editor.doc.edges.find((e: any) => e.to.node === 'turbulence')?.to.port,
      ),
    )
    .toBe('position');
  await page.locator('.tg-insp-ports[data-side=input] .tg-insp-port[data-port=b] button', { hasText: '↑' }).click();
  await expect
    .poll(() =>
      page.evaluate(() => (window as any).__texgraph.editor.doc.groups.turbulence.inputs.map((p: any) => p.name)),
    )
    .toEqual(['b', 'position']);
  await page.locator('.tg-insp-ports[data-side=output] button', { hasText: 'Add output' }).click();
  await expect
    .poll(() => page.evaluate(() => (window as any).__texgraph.editor.doc.groups.turbulence.outputs.length))
    .toBe(2);
  await page
    .locator('.tg-insp-ports[data-side=output] .tg-insp-port[data-port=output] button', { hasText: '×' })
    .click();
  await expect
    .poll(() =>
      page.evaluate(() => (window as any).__texgraph.editor.doc.groups.turbulence.outputs.map((p: any) => p.name)),
    )
    .toEqual(['t']);
  await page.screenshot({ path: `${SHOTS}/inside-5-interface.png` });

  // back inside, then reload: the view is still inside the group
  await tabAt(page, await partAt(page, [], 'turbulence', 'header'));
  expect((await view(page)).path).toEqual(inside);
  await page.waitForTimeout(500);
  await page.evaluate(() => (window as any).__texgraph.app.autosave.flush());
  await page.reload();
  await settle(page);
  expect((await view(page)).path).toEqual(inside);
  expect(
    await page.evaluate(() => (window as any).__texgraph.editor.doc.groups.turbulence.inputs.map((p: any) => p.name)),
  ).toEqual(['b', 'position']);

  // a share link opens inside the group too
  const other = await openShareLink(page, context);
  expect((await view(other)).path).toEqual(inside);
  await other.close();

  // an inner node turned into code and broken: the error shows on it, and on the group node outside
  await page.evaluate(() => (window as any).__texgraph.editor.edits.convertToCode('abs2', ['turbulence']));
  expect(
    await page.evaluate(
      () => (window as any).__texgraph.editor.doc.groups.turbulence.nodes.find((n: any) => n.id === 'abs2').type,
    ),
  ).toBe('code');
  await page.evaluate(() => {
    const ed = (window as any).__texgraph.editor;
    ed.store.dispatch({
      ops: [
        {
          kind: 'setCode',
          scope: { kind: 'group', id: 'turbulence' },
          node: 'abs2',
          code: 'float f(float x) { return x +; }',
        },
      ],
    });
  });
  await expect
    .poll(() => page.evaluate(() => (window as any).__texgraph.editor.errorsOf('abs2', ['turbulence']).length), {
      timeout: 10_000,
    })
    .toBeGreaterThan(0);
  await expect
    .poll(() =>
      page.evaluate(() => (window as any).__texgraph.editor.errorsOf('turbulence', []).map((d: any) => d.code)),
    )
    .toContain('inside-group');
});

test('Ctrl+Alt+G gives back exactly the nodes and wires that Ctrl+G took', async ({ page }) => {
  await openExample(page, 'marble.json');
  const sorted = () =>
    page.evaluate(() => {
      const d = (window as any).__texgraph.editor.doc;
      const by = (l: any[]) => [...l].sort((a, b) => (a.id < b.id ? -1 : 1));
      return JSON.stringify({ nodes: by(d.nodes), edges: by(d.edges), groups: d.groups });
    });
  const before = await sorted();
  const pixels = await mainPixels(page);
  await page.evaluate(() =>
    (window as any).__texgraph.editor.setSelection(['scale', 'rotate', 'turbulence', 'strength', 'stripes'], 'stripes'),
  );
  await page.locator('.tg-graph-canvas').focus();
  await page.keyboard.press('Control+G');
  await page.keyboard.press('Escape');
  await settle(page);
  expect(await page.evaluate(() => (window as any).__texgraph.editor.doc.nodes.length)).toBe(6);
  expect(maxDifference(pixels, await mainPixels(page))).toBe(0);
  await page.keyboard.press('Control+Alt+G');
  await settle(page);
  expect(await sorted()).toBe(before);
  expect(await page.evaluate(() => [...(window as any).__texgraph.editor.selection].sort())).toEqual([
    'rotate',
    'scale',
    'strength',
    'stripes',
    'turbulence',
  ]);
});

test('My nodes go to a file and come back in a fresh profile; a newer saved version updates the instances on request', async ({
  page,
  browser,
}) => {
  await openExample(page, 'group-turbulence.json');
  const header = await partAt(page, [], 'turbulence', 'header', 0.3, 0.5);
  await page.mouse.click(header.x, header.y);
  await page.locator('.tg-inspector [data-action=save-group]').click();
  await expect.poll(() => page.evaluate(() => (window as any).__texgraph.app.myNodes.all.length)).toBe(1);
  const download = page.waitForEvent('download');
  await menu(page, 'File', 'Export My nodes');
  const file = await (await download).path();
  expect(file).toBeTruthy();

  const fresh = await browser.newContext({ viewport: { width: 1440, height: 900 } });
  const p2 = await fresh.newPage();
  await p2.goto('/');
  await settle(p2);
  expect(await p2.evaluate(() => (window as any).__texgraph.app.myNodes.all.length)).toBe(0);
  const chooser = p2.waitForEvent('filechooser');
  await menu(p2, 'File', 'Import My nodes');
  await (await chooser).setFiles(file!);
  await expect
    .poll(() => p2.evaluate(() => (window as any).__texgraph.app.myNodes.all.map((n: any) => n.name)))
    .toEqual(['Turbulence']);
  await expect(p2.locator('.tg-status-text')).toContainText('1 added');
  await p2.locator('.tg-graph-canvas').focus();
  await p2.mouse.move(300, 700);
  await p2.keyboard.press('Shift+A');
  await p2.locator('.tg-palette-cat[data-category=group]').click();
  await expect(p2.locator('.tg-palette-item[data-saved]')).toHaveText(['Turbulence']);
  await p2.locator('.tg-palette-item[data-saved]').click();
  const inst = await p2.evaluate(() => (window as any).__texgraph.editor.active as string);
  const defOf = () =>
    p2.evaluate((inst) => {
      const d = (window as any).__texgraph.editor.doc;
      const g = d.groups[d.nodes.find((n: any) => n.id === inst).group];
      return { name: g.name, version: g.origin?.version, inner: g.nodes.length };
    }, inst);
  expect(await defOf()).toEqual({ name: 'Turbulence', version: 1, inner: 21 });

  // a newer version of the saved node arrives (a colleague's file): the instance offers the update
  const text = await p2.evaluate(() => (window as any).__texgraph.app.myNodes.exportText());
  const newer = JSON.parse(text);
  const node = newer.nodes[0];
  node.version = 2;
  node.name = 'Turbulence v2';
  node.groups[node.root].name = 'Turbulence v2';
  node.groups[node.root].nodes = node.groups[node.root].nodes.map((n: any) =>
    n.id === 'weight1' ? { ...n, params: { b: 2 } } : n,
  );
  await p2.evaluate(
    (t) => (window as any).__texgraph.app.importMyNodesText(t, 'turbulence-v2.json'),
    JSON.stringify(newer),
  );
  await expect(p2.locator('.tg-status-text')).toContainText('1 updated');
  await p2.evaluate((inst) => (window as any).__texgraph.editor.setSelection([inst], inst), inst);
  await expect(p2.locator('.tg-inspector .tg-insp-note')).toContainText('newer');
  await p2.locator('.tg-inspector [data-action=update-group]').click();
  await expect.poll(defOf).toEqual({ name: 'Turbulence v2', version: 2, inner: 21 });
  await expect(p2.locator('.tg-inspector [data-action=update-group]')).toHaveCount(0);
  // or kept as it was: one undo
  await p2.keyboard.press('Control+Z');
  await expect.poll(defOf).toEqual({ name: 'Turbulence', version: 1, inner: 21 });
  await fresh.close();
});

void drag;
