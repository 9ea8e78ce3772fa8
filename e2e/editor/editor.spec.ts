/**
 * The editor driven as a new user would: see the default texture, build a noise texture
 * from the palette, drag a slider (uniforms only, no program link), zoom into a node until
 * its code is editable, break and fix its GLSL, undo back to the start, reload.
 */
import { expect, test } from '@playwright/test';
import { contrast, differing, docJson, drag, mainPixels, nodePart, settle, socket, stats } from './app';

test.use({
  viewport: { width: 1440, height: 900 },
  permissions: ['clipboard-read', 'clipboard-write'],
  screenshot: 'only-on-failure',
});

test('build, tweak, break, fix, undo and reload a texture', async ({ page }) => {
  test.setTimeout(300_000);
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto('/');
  await settle(page);

  // 1. the default texture is rendered: real pixels with contrast in the main preview and on the nodes
  const first = await mainPixels(page);
  expect(first.width).toBeGreaterThan(100);
  expect(contrast(first)).toBeGreaterThan(20);
  const start = await docJson(page);
  const startNodes = JSON.parse(start).nodes.map((n: { id: string }) => n.id) as string[];
  for (const id of startNodes) {
    const img = await page.evaluate((id) => (window as any).__texgraph.app.previews.get(`|${id}`), id);
    expect(img, `preview of ${id}`).not.toBeNull();
  }

  const idOf = (type: string) =>
    page.evaluate(
      (t) => (window as any).__texgraph.editor.doc.nodes.find((n: any) => n.type === t)?.id as string,
      type,
    );
  const position = await idOf('input/position');
  const output = await idOf('output/surface');
  expect(position && output).toBeTruthy();
  // look at the whole graph and the empty space below it, where the new nodes go
  const below = await page.evaluate(() => {
    const ed = (window as any).__texgraph.editor;
    let x0 = Infinity,
      x1 = -Infinity,
      y1 = -Infinity;
    for (const l of ed.layouts.values()) {
      x0 = Math.min(x0, l.rect.x);
      x1 = Math.max(x1, l.rect.x + l.rect.w);
      y1 = Math.max(y1, l.rect.y + l.rect.h);
    }
    const zoom = Math.min(0.42, (ed.camera.width - 40) / (x1 - x0));
    const y = y1 + 80;
    ed.setCamera({ ...ed.camera, zoom, x: (x0 + x1) / 2, y: y - (ed.camera.height / 2 - 40) / zoom + 300 });
    return { x: (x0 + x1) / 2, y };
  });
  await settle(page);
  const canvas = await page.locator('.tg-graph-canvas').boundingBox();
  if (!canvas) throw new Error('no graph canvas');
  const worldToPage = (x: number, y: number) =>
    page.evaluate(
      ({ x, y }) => {
        const ed = (window as any).__texgraph.editor;
        const c = ed.camera;
        const r = ed.canvas.element.getBoundingClientRect();
        return { x: r.left + (x - c.x) * c.zoom + c.width / 2, y: r.top + (y - c.y) * c.zoom + c.height / 2 };
      },
      { x, y },
    );

  // 2. add nodes from the palette by searching
  const add = async (query: string, x: number, y: number) => {
    const at = await worldToPage(x, y);
    await page.mouse.move(at.x, at.y);
    await page.mouse.click(at.x, at.y);
    await page.keyboard.press('Shift+A');
    await expect(page.locator('.tg-palette')).toBeVisible();
    await page.keyboard.type(query, { delay: 20 });
    await page.keyboard.press('Enter');
    await expect(page.locator('.tg-palette')).toBeHidden();
    return page.evaluate(() => (window as any).__texgraph.editor.active as string);
  };
  const scale = await add('scale', below.x - 300, below.y + 10);
  const perlin = await add('perlin', below.x, below.y + 10);
  const ramp = await add('colour ramp', below.x + 300, below.y + 10);
  const types = await page.evaluate(
    (ids) => ids.map((id) => (window as any).__texgraph.editor.doc.nodes.find((n: { id: string }) => n.id === id).type),
    [scale, perlin, ramp],
  );
  expect(types).toEqual(['coord/scale', 'noise/perlin3', 'color/ramp']);

  // 3. connect position -> scale -> perlin -> ramp -> output by dragging between sockets
  const wire = async (a: string, ap: string, b: string, bp: string) =>
    drag(page, await socket(page, a, ap, 'out'), await socket(page, b, bp, 'in'));
  await wire(position, 'out', scale, 'p');
  await wire(scale, 'out', perlin, 'p');
  await wire(perlin, 'out', ramp, 't');
  await wire(ramp, 'out', output, 'color');
  const edges = await page.evaluate(() =>
    (window as any).__texgraph.editor.doc.edges.map(
      (e: any) => `${e.from.node}.${e.from.port}>${e.to.node}.${e.to.port}`,
    ),
  );
  expect(edges).toEqual(
    expect.arrayContaining([
      `${position}.out>${scale}.p`,
      `${scale}.out>${perlin}.p`,
      `${perlin}.out>${ramp}.t`,
      `${ramp}.out>${output}.color`,
    ]),
  );
  await settle(page);
  const noise = await mainPixels(page);
  expect(differing(first, noise)).toBeGreaterThan(0.2); // a different texture now
  expect(contrast(noise)).toBeGreaterThan(5);

  // 4. drag a slider: the pixels change, no program is linked (uniforms only), one undo step
  const before = await stats(page);
  const undoDepth = await page.evaluate(() => (window as any).__texgraph.editor.store.canUndo);
  expect(undoDepth).toBe(true);
  // select the scale node and frame it (.), so its widgets are big enough to grab
  const header = await nodePart(page, scale, 'header', 0.3, 0.5);
  await page.mouse.click(header.x, header.y);
  await page.keyboard.press('.');
  await page.waitForFunction(() => !(window as any).__texgraph.editor.view.animating);
  await settle(page);
  const slider = await nodePart(page, scale, { widget: 'uniform_factor' }, 0.3, 0.5);
  await drag(page, slider, { x: slider.x + 70, y: slider.y });
  await settle(page);
  const factor = await page.evaluate(
    (id) => (window as any).__texgraph.editor.doc.nodes.find((n: any) => n.id === id).params.uniform_factor,
    scale,
  );
  expect(factor).toBeGreaterThan(1.5);
  const tweaked = await mainPixels(page);
  expect(differing(noise, tweaked)).toBeGreaterThan(0.05);
  const after = await stats(page);
  expect(after.programLinks).toBe(before.programLinks);
  expect(after.shaderCompiles).toBe(before.shaderCompiles);

  // 5. zoom into the scale node with the wheel until its code shows in an editor
  const codeAt = await nodePart(page, scale, 'code', 0.5, 0.3);
  await page.mouse.move(codeAt.x, codeAt.y);
  const editorFor = page.locator(`.tg-code[data-node="${scale}"]`);
  for (let i = 0; i < 40 && !(await editorFor.count()); i++) {
    const p = await nodePart(page, scale, 'code', 0.5, 0.3);
    await page.mouse.move(p.x, p.y);
    await page.mouse.wheel(0, -120);
    await page.waitForTimeout(60);
  }
  await expect(editorFor).toBeVisible();
  // a library node's code is read-only, with a button that turns it into a code node
  await editorFor.locator('.tg-code-convert').click();
  const editable = page.locator(`.tg-code.editable[data-node="${scale}"]`);
  await expect(editable).toBeVisible();
  await settle(page);
  const good = await mainPixels(page);
  expect(differing(tweaked, good)).toBeLessThan(0.01); // same function, same picture

  // 6. introduce a GLSL error: it shows on that node at its line; the main preview keeps its image
  const returnLine = editable.locator('.cm-line', { hasText: 'return' });
  await returnLine.click();
  // after "return ": an undeclared name, which the GLSL compiler (not the parser) rejects
  await page.keyboard.press('Home');
  for (let i = 0; i < 'return '.length; i++) await page.keyboard.press('ArrowRight');
  await page.keyboard.type('undefined_value + ', { delay: 10 });
  await page.waitForTimeout(500); // the edit commits after a pause in typing
  await settle(page);
  await expect
    .poll(() => page.evaluate((id) => (window as any).__texgraph.editor.errorsOf(id).length, scale))
    .toBeGreaterThan(0);
  const err = await page.evaluate((id) => (window as any).__texgraph.editor.errorsOf(id)[0], scale);
  const codeLines = await page.evaluate(
    (id) => (window as any).__texgraph.editor.doc.nodes.find((n: any) => n.id === id).code.split('\n'),
    scale,
  );
  expect(codeLines[err.line - 1]).toContain('return undefined_value');
  expect(err.message).toMatch(/undefined_value|undeclared/i);
  await expect(editable.locator('.cm-lintRange-error')).toHaveCount(1);
  const kept = await mainPixels(page);
  expect(differing(good, kept)).toBe(0);
  await expect(page.locator('.tg-main-error')).toBeVisible();
  await page.screenshot({ path: test.info().outputPath('glsl-error.png') });

  // 7. fix it
  await page.keyboard.press('Home');
  for (let i = 0; i < 'return '.length; i++) await page.keyboard.press('ArrowRight');
  for (let i = 0; i < 'undefined_value + '.length; i++) await page.keyboard.press('Shift+ArrowRight');
  await page.keyboard.press('Delete');
  await page.waitForTimeout(500);
  await settle(page);
  await expect.poll(() => page.evaluate((id) => (window as any).__texgraph.editor.errorsOf(id).length, scale)).toBe(0);
  const fixed = await mainPixels(page);
  expect(differing(good, fixed)).toBeLessThan(0.01);

  // 8. undo everything, back to the start
  await page.keyboard.press('Escape');
  await page.locator('.tg-graph-canvas').focus();
  for (let i = 0; i < 60 && (await page.evaluate(() => (window as any).__texgraph.editor.store.canUndo)); i++)
    await page.keyboard.press('Control+Z');
  expect(await docJson(page)).toBe(start);
  await settle(page);
  expect(differing(first, await mainPixels(page))).toBeLessThan(0.01);

  // 9. make a change, reload, and find the graph (and the view) as it was
  await page.evaluate(() => (window as any).__texgraph.editor.view.frameAll(false));
  await page.keyboard.press('Control+Shift+Z'); // redo the first add: one node more than the start
  const saved = await docJson(page);
  expect(saved).not.toBe(start);
  const zoom = await page.evaluate(() => (window as any).__texgraph.editor.camera.zoom);
  await page.evaluate(() => (window as any).__texgraph.app.autosave.flush());
  await page.waitForTimeout(600);
  await page.evaluate(() => (window as any).__texgraph.app.autosave.flush());
  await page.reload();
  await settle(page);
  expect(await docJson(page)).toBe(saved);
  expect(await page.evaluate(() => (window as any).__texgraph.editor.camera.zoom)).toBeCloseTo(zoom, 3);
  expect(errors).toEqual([]);
});
