/**
 * Groups as a new user meets them (issue 5): build the marble of the design document's
 * Fig. 5.4 from nodes, group the noise and its harmonic series into "turbulence" (the
 * render stays the same, pixel for pixel), zoom into the group and change a parameter
 * inside, zoom out and see the result changed, save the group to My nodes, use it in a
 * second graph, reload and find both there.
 */
import { expect, test, type Page } from '@playwright/test';
import { contrast, differing, drag, mainPixels, settle, stats } from './app';
import { addNode, maxDifference, menu, partAt, view, wheelUntil, wire } from './groupsHelpers';

test.use({ viewport: { width: 1440, height: 900 }, screenshot: 'only-on-failure' });

const SHOTS = 'test-results/groups';

async function setView(page: Page, x: number, y: number, zoom: number): Promise<void> {
  await page.evaluate(
    ({ x, y, zoom }) => {
      const ed = (window as any).__texgraph.editor;
      ed.setCamera({ ...ed.camera, path: [], x, y, zoom });
    },
    { x, y, zoom },
  );
  await settle(page);
}

/** Types a value into the inspector's field for parameter `param` of the selected node. */
async function inspectorValue(page: Page, param: string, value: string): Promise<void> {
  const field = page
    .locator('.tg-inspector .tg-insp-row', {
      has: page.locator('.tg-insp-label', { hasText: new RegExp(`^${param}$`) }),
    })
    .locator('.tg-num')
    .first();
  await field.fill(value);
  await field.press('Enter');
}

async function select(page: Page, path: readonly string[], node: string): Promise<void> {
  const at = await partAt(page, path, node, 'header', 0.3, 0.5);
  await page.mouse.click(at.x, at.y);
  await expect.poll(() => page.evaluate(() => (window as any).__texgraph.editor.active)).toBe(node);
}

test('build the marble, group its turbulence, edit inside, save to My nodes, reuse it, reload', async ({ page }) => {
  test.setTimeout(420_000);
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto('/');
  await settle(page);

  // 1. a new graph, and the marble of Fig. 5.4 from nodes: position -> noise with a harmonic
  //    series (|noise(p)| + |noise(2p)| / 2) -> sin(x + turbulence) stripes -> colour ramp
  await menu(page, 'File', 'New');
  await expect.poll(() => page.evaluate(() => (window as any).__texgraph.editor.doc.nodes.length)).toBe(1);
  const output = await page.evaluate(() => (window as any).__texgraph.editor.doc.nodes[0].id as string);
  await setView(page, -900, 600, 0.45);
  const position = await addNode(page, 'position', -1900, 20, 'input/position');
  const perlin1 = await addNode(page, 'perlin', -1200, 470, 'noise/perlin3');
  const abs1 = await addNode(page, 'absolute', -960, 470, 'math/abs');
  const scale2 = await addNode(page, 'scale', -1680, 920, 'coord/scale');
  const perlin2 = await addNode(page, 'perlin', -1440, 920, 'noise/perlin3');
  const abs2 = await addNode(page, 'absolute', -1200, 920, 'math/abs');
  const half = await addNode(page, 'multiply', -960, 920, 'math/multiply');
  const sum = await addNode(page, 'add', -720, 470, 'math/add');
  const stripes = await addNode(page, 'stripes', -500, 20, 'pattern/stripes');
  const ramp = await addNode(page, 'colour ramp', -260, 20, 'color/ramp');
  await wire(page, [], position, 'out', perlin1, 'p');
  await wire(page, [], position, 'out', scale2, 'p');
  await wire(page, [], scale2, 'out', perlin2, 'p');
  await wire(page, [], perlin1, 'out', abs1, 'x');
  await wire(page, [], perlin2, 'out', abs2, 'x');
  await wire(page, [], abs2, 'out', half, 'a');
  await wire(page, [], abs1, 'out', sum, 'a');
  await wire(page, [], half, 'out', sum, 'b');
  await wire(page, [], position, 'out', stripes, 'p');
  await wire(page, [], sum, 'out', stripes, 'distortion');
  await wire(page, [], stripes, 'out', ramp, 't');
  await wire(page, [], ramp, 'out', output, 'color');
  // the second octave: twice the frequency, half the amplitude
  await select(page, [], scale2);
  await inspectorValue(page, 'uniform_factor', '2');
  await select(page, [], half);
  await inspectorValue(page, 'b', '0.5');
  await settle(page);
  const doc0 = await page.evaluate(() => (window as any).__texgraph.editor.doc);
  expect(doc0.nodes.find((n: any) => n.id === scale2).params.uniform_factor).toBe(2);
  expect(doc0.nodes.find((n: any) => n.id === half).params.b).toBe(0.5);
  const ungrouped = await mainPixels(page);
  expect(contrast(ungrouped)).toBeGreaterThan(10);
  await page.screenshot({ path: `${SHOTS}/e2e-1-marble.png` });

  // 2. box-select the noise and the harmonic series (Ctrl-drag on empty canvas), Ctrl+G, name it
  const a = await page.evaluate(() => {
    const ed = (window as any).__texgraph.editor;
    const r = ed.screenRectOf({ x: -1800, y: 430, w: 1200, h: 990 }, []);
    const c = ed.canvas.element.getBoundingClientRect();
    return { x0: c.left + r.x, y0: c.top + r.y, x1: c.left + r.x + r.w, y1: c.top + r.y + r.h };
  });
  await drag(page, { x: a.x0, y: a.y0 }, { x: a.x1, y: a.y1 }, ['Control']);
  const selected = await page.evaluate(() => [...(window as any).__texgraph.editor.selection].sort());
  expect(selected).toEqual([perlin1, abs1, scale2, perlin2, abs2, half, sum].sort());
  await page.keyboard.press('Control+G');
  const entry = page.locator('.tg-text-entry');
  await expect(entry).toBeVisible();
  await entry.fill('turbulence');
  await entry.press('Enter');
  await settle(page);
  const grouped = await page.evaluate(() => {
    const d = (window as any).__texgraph.editor.doc;
    const defs = Object.values(d.groups) as any[];
    return {
      root: d.nodes.map((n: any) => n.type).sort(),
      defs: defs.map((g) => ({
        id: g.id,
        name: g.name,
        inputs: g.inputs.map((p: any) => `${p.name}:${p.type}`),
        outputs: g.outputs.map((p: any) => `${p.name}:${p.type}`),
        inner: g.nodes.length,
      })),
      instance: d.nodes.find((n: any) => n.type === 'group')?.id,
    };
  });
  expect(grouped.root).toEqual(['color/ramp', 'group', 'input/position', 'output/surface', 'pattern/stripes']);
  expect(grouped.defs).toEqual([
    { id: expect.any(String), name: 'turbulence', inputs: ['p:vec3'], outputs: ['out:float'], inner: 9 },
  ]);
  const g = grouped.instance as string;
  const groupId = grouped.defs[0].id as string;
  // the same program structure, compiled as a group function: the same pixels
  const groupedPixels = await mainPixels(page);
  expect(maxDifference(ungrouped, groupedPixels), 'grouping changes no pixel').toBe(0);
  await page.screenshot({ path: `${SHOTS}/e2e-2-grouped.png` });

  // 3. zoom into the group with the wheel, over the multiply inside, until its widgets are drawn (their labels readable) and can be dragged
  const inside = [g];
  await wheelUntil(
    page,
    () => partAt(page, inside, half, { widget: 'b' }),
    -120,
    async () => {
      const v = await view(page);
      return v.path.length === 1 && v.zoom > 0.95;
    },
  );
  await settle(page);
  await page.screenshot({ path: `${SHOTS}/e2e-3-inside.png` });
  await expect(page.locator('.tg-breadcrumb .tg-crumb.current')).toContainText('turbulence');
  // inner nodes have their own previews, keyed by their path
  const innerPreview = await page.evaluate(
    ({ g, perlin1 }) => (window as any).__texgraph.app.previews.get(`${g}|${perlin1}`) !== null,
    { g, perlin1 },
  );
  expect(innerPreview).toBe(true);
  const groupPreviewBefore = await page.evaluate(
    (g) => (window as any).__texgraph.app.previews.get(`|${g}`)?.version ?? -1,
    g,
  );
  const before = await stats(page);
  const slider = await partAt(page, inside, half, { widget: 'b' }, 0.3, 0.5);
  await drag(page, slider, { x: slider.x + 90, y: slider.y });
  await settle(page);
  const b = await page.evaluate(
    ({ groupId, half }) =>
      (window as any).__texgraph.editor.doc.groups[groupId].nodes.find((n: any) => n.id === half).params.b,
    { groupId, half },
  );
  expect(b).toBeGreaterThan(0.7);
  const after = await stats(page);
  expect(after.programLinks, 'an inner parameter is a uniform: no program is linked').toBe(before.programLinks);

  // 4. zoom back out: the group node's preview and the render show the change
  await wheelUntil(
    page,
    async () => ({ x: 500, y: 450 }),
    120,
    async () => {
      const v = await view(page);
      return v.path.length === 0 && v.zoom < 0.6;
    },
  );
  await settle(page);
  const changed = await mainPixels(page);
  expect(differing(groupedPixels, changed)).toBeGreaterThan(0.02);
  const groupPreviewAfter = await page.evaluate(
    (g) => (window as any).__texgraph.app.previews.get(`|${g}`)?.version ?? -1,
    g,
  );
  expect(groupPreviewAfter).toBeGreaterThan(groupPreviewBefore);
  await page.screenshot({ path: `${SHOTS}/e2e-4-out-again.png` });

  // 5. save it to My nodes from the inspector
  await select(page, [], g);
  await page.locator('.tg-inspector [data-action=save-group]').click();
  await expect
    .poll(() => page.evaluate(() => (window as any).__texgraph.app.myNodes.all.map((n: any) => n.name)))
    .toEqual(['turbulence']);
  await expect(page.locator('.tg-status-text')).toContainText('My nodes');

  // 6. a second graph that uses it, from the palette's My nodes section
  await menu(page, 'File', 'New');
  await expect.poll(() => page.evaluate(() => (window as any).__texgraph.editor.doc.nodes.length)).toBe(1);
  const output2 = await page.evaluate(() => (window as any).__texgraph.editor.doc.nodes[0].id as string);
  await setView(page, -300, 150, 0.7);
  const at = await page.evaluate(() => {
    const ed = (window as any).__texgraph.editor;
    const r = ed.screenRectOf({ x: -260, y: 20, w: 0, h: 0 }, []);
    const c = ed.canvas.element.getBoundingClientRect();
    return { x: c.left + r.x, y: c.top + r.y };
  });
  await page.mouse.move(at.x, at.y);
  await page.keyboard.press('Shift+A');
  await page.locator('.tg-palette-cat[data-category=group]').click();
  await expect(page.locator('.tg-palette-item[data-saved]')).toHaveText(['turbulence']);
  await page.locator('.tg-palette-item[data-saved]').click();
  const reused = await page.evaluate(() => (window as any).__texgraph.editor.active as string);
  const position2 = await addNode(page, 'position', -560, 20, 'input/position');
  await wire(page, [], position2, 'out', reused, 'p');
  await wire(page, [], reused, 'out', output2, 'color');
  await settle(page);
  const second = await mainPixels(page);
  expect(contrast(second)).toBeGreaterThan(5);
  const secondDoc = await page.evaluate(() => JSON.stringify((window as any).__texgraph.editor.doc));
  await page.screenshot({ path: `${SHOTS}/e2e-5-second-graph.png` });

  // 7. reload: the second graph (autosaved) and My nodes are both there
  await page.evaluate(() => (window as any).__texgraph.app.autosave.flush());
  await page.reload();
  await settle(page);
  await page.evaluate(() => (window as any).__texgraph.app.myNodes.ready);
  const reloaded = await page.evaluate(() => {
    const d = (window as any).__texgraph.editor.doc;
    const inst = d.nodes.find((n: any) => n.type === 'group');
    return {
      nodes: d.nodes.length,
      name: d.groups[inst.group].name,
      origin: d.groups[inst.group].origin?.version,
      saved: (window as any).__texgraph.app.myNodes.all.map((n: any) => n.name),
    };
  });
  expect(reloaded).toEqual({ nodes: 3, name: 'turbulence', origin: 1, saved: ['turbulence'] });
  expect(await page.evaluate(() => (window as any).__texgraph.editor.doc.nodes)).toEqual(JSON.parse(secondDoc).nodes);
  await page.locator('.tg-graph-canvas').focus();
  await page.keyboard.press('Shift+A');
  await page.locator('.tg-palette-cat[data-category=group]').click();
  await expect(page.locator('.tg-palette-item[data-saved]')).toHaveText(['turbulence']);
  await page.keyboard.press('Escape');
  expect(errors).toEqual([]);
});
