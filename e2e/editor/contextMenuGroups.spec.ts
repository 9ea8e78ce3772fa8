/**
 * The node context menu's group entries, driven by right-clicks as a user would: Group
 * selection (Ctrl+G), Ungroup (Ctrl+Alt+G), Enter / Leave group (Tab) and Save group to My
 * nodes, each greyed out where it does not apply, each doing what its key does.
 */
import { expect, test, type Page } from '@playwright/test';
import { settle } from './app';
import { partAt, view } from './groupsHelpers';

test.use({ viewport: { width: 1440, height: 900 }, screenshot: 'only-on-failure' });

type Entry = { command: string; label: string; enabled: boolean };

/** Right-clicks a node's header (at `path`) and lists the menu's group entries. */
async function openMenu(page: Page, path: string[], node: string): Promise<Entry[]> {
  const at = await partAt(page, path, node, 'header', 0.4, 0.5);
  await page.mouse.click(at.x, at.y, { button: 'right' });
  const menu = page.locator('.tg-node-menu');
  await expect(menu).toBeVisible();
  return menu.locator('[data-command]').evaluateAll((els) =>
    els.map((e) => ({
      command: (e as HTMLElement).dataset.command!,
      label: e.querySelector('.label')!.textContent!,
      enabled: !(e as HTMLButtonElement).disabled,
    })),
  );
}

function enabled(entries: Entry[]): Record<string, boolean> {
  return Object.fromEntries(entries.map((e) => [e.command, e.enabled]));
}

/** The document without layout noise: nodes and edges sorted by id, and the groups. */
async function sortedDoc(page: Page): Promise<string> {
  return page.evaluate(() => {
    const d = (window as any).__texgraph.editor.doc;
    const by = (l: any[]) => [...l].sort((a, b) => (a.id < b.id ? -1 : 1));
    return JSON.stringify({ nodes: by(d.nodes), edges: by(d.edges), groups: d.groups });
  });
}

async function animationDone(page: Page): Promise<void> {
  await page.waitForFunction(() => !(window as any).__texgraph.editor.view.animating);
  await settle(page);
}

test('context menu: group, enter, leave, save to My nodes and ungroup, each only where it applies', async ({
  page,
}) => {
  test.setTimeout(240_000);
  await page.goto('/');
  await settle(page);
  const original = await sortedDoc(page);
  const selection = ['scale', 'rotate', 'turbulence'];

  // a single plain node at the root: it can be grouped; nothing to ungroup, enter or save
  expect(enabled(await openMenu(page, [], 'stripes'))).toEqual({
    copy: true,
    duplicate: true,
    delete: true,
    group: true,
    ungroup: false,
    'enter-group': false,
    'save-group': false,
  });
  await page.keyboard.press('Escape');
  // the output cannot be grouped
  expect(enabled(await openMenu(page, [], 'output'))).toMatchObject({ group: false });
  await page.keyboard.press('Escape');

  // right-clicking a node of a selection keeps the selection: "Group 3 nodes"
  await page.evaluate((ids) => (window as any).__texgraph.editor.setSelection(ids, ids[0]), selection);
  const entries = await openMenu(page, [], 'turbulence');
  expect(entries.find((e) => e.command === 'group')).toEqual({
    command: 'group',
    label: 'Group 3 nodes',
    enabled: true,
  });
  await page.screenshot({ path: test.info().outputPath('menu-group.png') });
  await page.locator('.tg-node-menu [data-command=group]').click();
  await page.keyboard.press('Escape'); // the name entry Ctrl+G opens
  await settle(page);
  const byMenu = await sortedDoc(page);
  const group: string = await page.evaluate(
    () => (window as any).__texgraph.editor.doc.nodes.find((n: any) => n.type === 'group').id,
  );
  expect(
    await page.evaluate((g) => {
      const d = (window as any).__texgraph.editor.doc;
      return d.groups[d.nodes.find((n: any) => n.id === g).group].nodes
        .filter((n: any) => !n.type.startsWith('group/'))
        .map((n: any) => n.id)
        .sort();
    }, group),
  ).toEqual([...selection].sort());
  // the same as Ctrl+G: undo (one step) and group with the key instead
  await page.locator('.tg-graph-canvas').focus();
  await page.keyboard.press('Control+Z');
  await settle(page);
  expect(await sortedDoc(page)).toBe(original);
  await page.evaluate((ids) => (window as any).__texgraph.editor.setSelection(ids, ids[0]), selection);
  await page.keyboard.press('Control+G');
  await page.keyboard.press('Escape');
  await settle(page);
  expect(await sortedDoc(page)).toBe(byMenu);

  // on the group node: ungroup, enter and save apply
  expect(enabled(await openMenu(page, [], group))).toEqual({
    copy: true,
    duplicate: true,
    delete: true,
    group: true,
    ungroup: true,
    'enter-group': true,
    'save-group': true,
  });
  await page.screenshot({ path: test.info().outputPath('menu-group-node.png') });
  await page.locator('.tg-node-menu [data-command=save-group]').click();
  await expect.poll(() => page.evaluate(() => (window as any).__texgraph.app.myNodes.all.length)).toBe(1);
  // the group records where it was saved once the save has finished (My nodes lists it a moment before)
  await expect
    .poll(() =>
      page.evaluate((g) => {
        const d = (window as any).__texgraph.editor.doc;
        return Boolean(d.groups[d.nodes.find((n: any) => n.id === g).group].origin);
      }, group),
    )
    .toBe(true);
  // saved once: the entry now offers to save again
  expect((await openMenu(page, [], group)).find((e) => e.command === 'save-group')?.label).toBe(
    'Save group again to My nodes',
  );
  await page.locator('.tg-node-menu [data-command=enter-group]').click();
  await animationDone(page);
  expect((await view(page)).path).toEqual([group]);

  // inside: the inner node's menu leaves the group (Tab's other half)
  const entriesInside = await openMenu(page, [group], 'turbulence');
  expect(entriesInside.map((e) => e.command)).toContain('leave-group');
  expect(enabled(entriesInside)).toMatchObject({ 'leave-group': true, ungroup: false, 'save-group': false });
  await page.locator('.tg-node-menu [data-command=leave-group]').click();
  await animationDone(page);
  expect((await view(page)).path).toEqual([]);

  // ungroup from the menu gives back the graph as it was
  await openMenu(page, [], group);
  await page.locator('.tg-node-menu [data-command=ungroup]').click();
  await settle(page);
  expect(await sortedDoc(page)).toBe(original);
  expect(await page.evaluate(() => [...(window as any).__texgraph.editor.selection].sort())).toEqual(
    [...selection].sort(),
  );
});
