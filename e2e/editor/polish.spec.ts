/**
 * The editor's finishing touches, driven through the page: the value under the cursor on
 * a node preview, per-node preview modes (persisted), PNG and GLSL export, opening files
 * by drag and drop and Ctrl+O, trackpad pinch and two-finger scroll, conversion pills
 * that stay visible between close cards.
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { PNG } from 'pngjs';
import { compile } from '../../src/compiler/compile';
import type { GraphDocument } from '../../src/graph/types';
import { turbulence } from '../../test/reference/fractal';
import { improvedNoise } from '../../test/reference/improvedNoise';
import { differing, docJson, fileChooser, mainPixels, nodePart, settle } from './app';

test.use({ viewport: { width: 1440, height: 900 }, screenshot: 'only-on-failure' });

/** Pixels of a node's cached preview image, top row first. */
async function previewPixels(page: Page, node: string): Promise<{ width: number; height: number; data: number[] }> {
  return page.evaluate((node) => {
    const img = (window as any).__texgraph.app.previews.get(`|${node}`);
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const ctx = c.getContext('2d')!;
    ctx.drawImage(img.source, 0, 0, img.width, img.height);
    return {
      width: img.width,
      height: img.height,
      data: Array.from(ctx.getImageData(0, 0, img.width, img.height).data),
    };
  }, node);
}

/** Centres the view on a node at a zoom. */
async function look(page: Page, node: string, zoom: number): Promise<void> {
  await page.evaluate(
    ({ node, zoom }) => {
      const ed = (window as any).__texgraph.editor;
      const l = ed.layouts.get(node);
      ed.setCamera({ ...ed.camera, zoom, x: l.rect.x + l.rect.w / 2, y: l.rect.y + l.rect.h / 2 });
    },
    { node, zoom },
  );
  await settle(page);
}

/**
 * Where the pointer the page last reported is on a node's preview as drawn, as fractions
 * (u right, v down): pointer events carry whole pixels, not the fractions the test aimed at.
 */
async function pointerOnPreview(page: Page, node: string): Promise<{ u: number; v: number }> {
  return page.evaluate((node) => {
    const ed = (window as any).__texgraph.editor;
    const l = ed.layouts.get(node);
    const d = Math.min(1, Math.max(0, (ed.camera.zoom - 0.34) / (0.52 - 0.34)));
    const t = 1 - d * d * (3 - 2 * d);
    const w = l.preview.w + t * (l.rect.w - 8 - l.preview.w);
    const x = l.preview.x - t * (l.preview.x - l.rect.x - 4);
    const c = ed.camera,
      p = ed.canvas.pointer;
    const wx = (p.x - c.width / 2) / c.zoom + c.x,
      wy = (p.y - c.height / 2) / c.zoom + c.y;
    return { u: (wx - x) / w, v: (wy - l.preview.y) / w };
  }, node);
}

/** The numbers the hover readout shows. */
async function readout(page: Page): Promise<number[]> {
  const box = page.locator('.tg-readout');
  await expect(box).toBeVisible();
  const text = (await box.textContent()) ?? '';
  return [...text.matchAll(/-?\d+(?:\.\d+)?(?:e-?\d+)?/g)].map((m) => Number(m[0]));
}

test('hovering a node preview shows the value of the graph at that point', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  for (const [zoom, name] of [
    [1.1, 'close'],
    [0.3, 'far'],
  ] as const) {
    await look(page, 'scale', zoom);
    const size = await page.evaluate(() => (window as any).__texgraph.app.previews.get('|scale').width as number);
    for (const [fx, fy] of [
      [0.25, 0.75],
      [0.8, 0.1],
      [0.5, 0.5],
    ]) {
      // the preview rectangle as drawn (far away it fills the card)
      const at = await page.evaluate(
        ({ fx, fy }) => {
          const ed = (window as any).__texgraph.editor;
          const l = ed.layouts.get('scale');
          const d = Math.min(1, Math.max(0, (ed.camera.zoom - 0.34) / (0.52 - 0.34)));
          const detail = d * d * (3 - 2 * d);
          const t = 1 - detail;
          const w = l.preview.w + t * (l.rect.w - 8 - l.preview.w);
          const x = l.preview.x - t * (l.preview.x - l.rect.x - 4);
          const c = ed.camera,
            r = ed.canvas.element.getBoundingClientRect();
          return {
            x: r.left + (x + w * fx - c.x) * c.zoom + c.width / 2,
            y: r.top + (l.preview.y + w * fy - c.y) * c.zoom + c.height / 2,
            u: fx,
            v: fy,
          };
        },
        { fx, fy },
      );
      await page.mouse.move(at.x - 3, at.y - 3);
      await page.mouse.move(at.x, at.y);
      const shown = await readout(page);
      // a position is labelled x/y/z, not as a colour, and shows no colour swatch
      expect(await page.locator('.tg-readout').textContent()).toMatch(/^x -?[\d.]+\s+y -?[\d.]+\s+z -?[\d.]+$/);
      await expect(page.locator('.tg-readout-swatch')).toBeHidden();
      // Position (x, y of the node slice, z = 0.3) -> translate by (0, 0, 0.4) -> scale by 2, at the pixel's centre
      const { u, v } = await pointerOnPreview(page, 'scale');
      const cx = (Math.floor(u * size) + 0.5) / size;
      const cy = 1 - (Math.floor(v * size) + 0.5) / size;
      // a node preview shows [-1.5, 2.5]^2 at z = 0.3 (render/preview/previewDisplay.ts)
      const expected = [2 * (-1.5 + 4 * cx), 2 * (-1.5 + 4 * cy), 2 * (0.3 + 0.4)];
      expect(shown.length, `${name} ${fx},${fy}`).toBe(3);
      for (let i = 0; i < 3; i++)
        expect(
          Math.abs(shown[i] - expected[i]),
          `${name} (${fx}, ${fy}) component ${i}: ${shown} vs ${expected}`,
        ).toBeLessThan(1e-3);
      if (name === 'close' && fx === 0.25) await page.screenshot({ path: test.info().outputPath('readout-scale.png') });
    }
  }
  // turbulence of that point, against the CPU reference (Perlin's improved noise), unfiltered:
  // the node preview's 4-unit slice is minified enough for the filter to average some octaves
  await page.evaluate(() => (window as any).__texgraph.editor.edits.setParam('turbulence', 'filtered', false));
  await look(page, 'turbulence', 1.1);
  const size = await page.evaluate(() => (window as any).__texgraph.app.previews.get('|turbulence').width as number);
  for (const [fx, fy] of [
    [0.3, 0.6],
    [0.7, 0.2],
  ]) {
    const at = await nodePart(page, 'turbulence', 'preview', fx, fy);
    await page.mouse.move(at.x - 2, at.y);
    await page.mouse.move(at.x, at.y);
    const shown = await readout(page);
    const { u, v } = await pointerOnPreview(page, 'turbulence');
    const cx = (Math.floor(u * size) + 0.5) / size;
    const cy = 1 - (Math.floor(v * size) + 0.5) / size;
    const slice = (t: number) => Math.fround(-1.5 + 4 * Math.fround(t));
    const p = [slice(cx) * 2, slice(cy) * 2, Math.fround(Math.fround(0.3) + Math.fround(0.4)) * 2];
    const expected = turbulence((q) => improvedNoise(q[0], q[1], q[2]), p, 0, 0.6, {
      octaves: 3,
      lacunarity: 2.5,
      float32: true,
    });
    expect(shown).toHaveLength(1);
    expect(
      Math.abs(shown[0] - expected),
      `turbulence at (${fx}, ${fy}): shown ${shown[0]}, reference ${expected}`,
    ).toBeLessThan(2e-3);
  }
  await page.screenshot({ path: test.info().outputPath('readout-turbulence.png') });
  // a colour is labelled r/g/b/a and shown as a swatch
  await look(page, 'ramp', 1.1);
  const onRamp = await nodePart(page, 'ramp', 'preview', 0.5, 0.5);
  await page.mouse.move(onRamp.x - 2, onRamp.y);
  await page.mouse.move(onRamp.x, onRamp.y);
  expect(await readout(page)).toHaveLength(4);
  expect(await page.locator('.tg-readout').textContent()).toMatch(/^r [\d.]+\s+g [\d.]+\s+b [\d.]+\s+a [\d.]+$/);
  await expect(page.locator('.tg-readout-swatch')).toBeVisible();
  // off the preview: no readout
  const header = await nodePart(page, 'turbulence', 'header', 0.5, 0.5);
  await page.mouse.move(header.x, header.y);
  await expect(page.locator('.tg-readout')).toBeHidden();
});

test('a node preview switches between slice, sphere and plot from its context menu, and the mode survives a reload', async ({
  page,
}) => {
  await page.goto('/');
  await settle(page);
  await look(page, 'turbulence', 1);
  const slice = await previewPixels(page, 'turbulence');
  const shots: Record<string, { width: number; height: number; data: number[] }> = { slice };
  for (const mode of ['sphere', 'plot'] as const) {
    const at = await nodePart(page, 'turbulence', 'preview', 0.5, 0.5);
    await page.mouse.click(at.x, at.y, { button: 'right' });
    const menu = page.locator('.tg-node-menu');
    await expect(menu).toBeVisible();
    if (mode === 'sphere') await page.screenshot({ path: test.info().outputPath('node-menu.png') });
    await menu.locator(`[data-mode=${mode}]`).click();
    await expect(menu).toBeHidden();
    expect(
      await page.evaluate(
        () => (window as any).__texgraph.editor.doc.nodes.find((n: any) => n.id === 'turbulence').preview,
      ),
    ).toBe(mode);
    await settle(page);
    shots[mode] = await previewPixels(page, 'turbulence');
    await page.screenshot({ path: test.info().outputPath(`preview-${mode}.png`) });
  }
  // every mode draws a different picture
  expect(differing(shots.slice, shots.sphere)).toBeGreaterThan(0.3);
  expect(differing(shots.slice, shots.plot)).toBeGreaterThan(0.3);
  expect(differing(shots.sphere, shots.plot)).toBeGreaterThan(0.3);
  // the sphere leaves its corners empty; the slice covers them
  const corner = (img: { width: number; data: number[] }) => img.data[3];
  expect(corner(shots.slice)).toBe(255);
  expect(corner(shots.sphere)).toBe(0);
  // one undo goes back to the sphere
  await page.locator('.tg-graph-canvas').focus();
  await page.keyboard.press('Control+Z');
  expect(
    await page.evaluate(
      () => (window as any).__texgraph.editor.doc.nodes.find((n: any) => n.id === 'turbulence').preview,
    ),
  ).toBe('sphere');
  await page.keyboard.press('Control+Shift+Z');
  await page.evaluate(() => (window as any).__texgraph.app.autosave.flush());
  await page.reload();
  await settle(page);
  expect(
    await page.evaluate(
      () => (window as any).__texgraph.editor.doc.nodes.find((n: any) => n.id === 'turbulence').preview,
    ),
  ).toBe('plot');
  await look(page, 'turbulence', 1);
  expect(differing(shots.plot, await previewPixels(page, 'turbulence'))).toBeLessThan(0.01);
});

/** Runs `action` and returns the file it makes the page download. */
async function downloaded(page: Page, action: () => Promise<void>): Promise<{ name: string; bytes: Buffer }> {
  const [file] = await Promise.all([page.waitForEvent('download'), action()]);
  const path = await file.path();
  return { name: file.suggestedFilename(), bytes: readFileSync(path) };
}

/** Channel `c` of an image at texture point (tx, ty) in [0, 1] (ty from the top), interpolated between pixel centres. */
function bilinear(
  img: { width: number; height: number; data: Uint8Array | Buffer },
  tx: number,
  ty: number,
  c: number,
): number {
  const fx = Math.min(img.width - 1, Math.max(0, tx * img.width - 0.5));
  const fy = Math.min(img.height - 1, Math.max(0, ty * img.height - 0.5));
  const x0 = Math.floor(fx),
    y0 = Math.floor(fy);
  const x1 = Math.min(img.width - 1, x0 + 1),
    y1 = Math.min(img.height - 1, y0 + 1);
  const at = (x: number, y: number) => img.data[(y * img.width + x) * 4 + c];
  const top = at(x0, y0) + (at(x1, y0) - at(x0, y0)) * (fx - x0);
  const bottom = at(x0, y1) + (at(x1, y1) - at(x0, y1)) * (fx - x0);
  return top + (bottom - top) * (fy - y0);
}

async function exportPng(page: Page, w: number, h: number): Promise<{ name: string; png: PNG }> {
  const file = await downloaded(page, async () => {
    await page.locator('[data-menu=File]').dispatchEvent('pointerdown');
    await page.locator('.tg-dropdown-item', { hasText: 'Export PNG' }).click();
    const dialog = page.locator('.tg-dialog');
    await dialog.locator('[name=w]').fill(String(w));
    await dialog.locator('[name=h]').fill(String(h));
    await dialog.locator('button', { hasText: 'Export' }).click();
  });
  return { name: file.name, png: PNG.sync.read(file.bytes) };
}

test('Export PNG renders the 2D view at the size asked for; Export GLSL saves the compiled shader', async ({
  page,
}) => {
  test.setTimeout(240_000);
  await page.goto('/');
  await settle(page);
  await page.locator('[data-shape="2d"]').click();
  await settle(page);
  const view = await mainPixels(page);
  await page.screenshot({ path: test.info().outputPath('main-2d.png') });

  // at the view's own size: the view's pixels
  const same = await exportPng(page, view.width, view.height);
  expect([same.png.width, same.png.height]).toEqual([view.width, view.height]);
  expect(same.name).toBe(`marble-${view.width}x${view.height}.png`);
  expect(differing({ data: Array.from(same.png.data) }, view, 2)).toBeLessThan(0.001);

  // at 1024 x 1024: the texture square the view's shorter side spans, at four times the detail
  const big = await exportPng(page, 1024, 1024);
  expect([big.png.width, big.png.height]).toEqual([1024, 1024]);
  writeFileSync(test.info().outputPath('export-1024.png'), PNG.sync.write(big.png));
  const { width: W, height: H } = view;
  const s = Math.min(W, H);
  let compared = 0,
    off = 0;
  for (let j = 0; j < H; j += 3) {
    for (let i = 0; i < W; i += 3) {
      // texture coordinates of the view pixel's centre (the view shows [0, 1] along its shorter side, centred)
      const tx = (i + 0.5 - (W - s) / 2) / s;
      const ty = (j + 0.5 - (H - s) / 2) / s; // from the top
      if (tx < 0 || tx >= 1 || ty < 0 || ty >= 1) continue;
      const a = (j * W + i) * 4;
      compared++;
      if ([0, 1, 2].some((c) => Math.abs(view.data[a + c] - bilinear(big.png, tx, ty, c)) > 4)) off++;
    }
  }
  expect(compared).toBeGreaterThan(5000);
  expect(off / compared).toBeLessThan(0.01);
  // a texture, not a flat fill
  const lum = Array.from({ length: 64 }, (_, k) => big.png.data[(k * 16 * 1024 + k * 16) * 4]);
  expect(Math.max(...lum) - Math.min(...lum)).toBeGreaterThan(40);

  // GLSL: exactly what the compiler makes of the document
  const glsl = await downloaded(page, async () => {
    await page.locator('[data-menu=File]').dispatchEvent('pointerdown');
    await page.locator('.tg-dropdown-item', { hasText: 'Export GLSL' }).click();
  });
  expect(glsl.name).toBe('marble.frag');
  const doc = JSON.parse(await docJson(page));
  const expected = compile({ format: 'texgraph/1', name: 'Marble', ...doc } as GraphDocument).source;
  expect(expected).toMatch(/^#version 300 es/);
  expect(glsl.bytes.toString('utf8')).toBe(expected);
});

/** Drops a file on the graph canvas through a synthetic DataTransfer, as a file manager would. */
async function dropFile(page: Page, name: string, text: string): Promise<void> {
  await page.evaluate(
    ({ name, text }) => {
      const target = document.querySelector('.tg-graph-canvas')!;
      const dt = new DataTransfer();
      dt.items.add(new File([text], name, { type: 'application/json' }));
      const r = target.getBoundingClientRect();
      const init = { dataTransfer: dt, bubbles: true, cancelable: true, clientX: r.left + 200, clientY: r.top + 200 };
      target.dispatchEvent(new DragEvent('dragenter', init));
      target.dispatchEvent(new DragEvent('dragover', init));
      target.dispatchEvent(new DragEvent('drop', init));
    },
    { name, text },
  );
}

test('open a graph file by dropping it or with Ctrl+O; a broken drop shows why and keeps the graph', async ({
  page,
}) => {
  await page.goto('/');
  await settle(page);
  const wood = readFileSync('public/examples/wood.json', 'utf8');
  const woodDoc = JSON.parse(wood) as GraphDocument;
  const start = await docJson(page);

  // a broken file: the dialog lists the JSON paths, the graph stays
  const broken = JSON.stringify({
    format: 'texgraph/1',
    nodes: [{ id: 'a', type: 'noise/perlin3', position: ['x', 0], params: {} }],
    edges: [],
    groups: {},
  });
  await dropFile(page, 'broken.json', broken);
  const dialog = page.locator('.tg-dialog');
  await expect(dialog).toBeVisible();
  await expect(dialog).toContainText('broken.json could not be opened');
  await expect(dialog.locator('.tg-diagnostics code').first()).toContainText('nodes[0]');
  await page.screenshot({ path: test.info().outputPath('drop-broken.png') });
  await dialog.locator('button', { hasText: 'Close' }).click();
  expect(await docJson(page)).toBe(start);
  // not JSON at all
  await dropFile(page, 'notes.json', 'this is not { json');
  await expect(dialog).toBeVisible();
  await expect(dialog.locator('.tg-diagnostics')).toContainText(/JSON/i);
  await dialog.locator('button', { hasText: 'Close' }).click();
  expect(await docJson(page)).toBe(start);

  // a good file opens
  await dropFile(page, 'wood.json', wood);
  await expect.poll(() => page.evaluate(() => (window as any).__texgraph.editor.doc.name)).toBe(woodDoc.name);
  const opened = JSON.parse(await docJson(page));
  expect(opened.nodes.map((n: { id: string }) => n.id)).toEqual(woodDoc.nodes.map((n) => n.id));
  expect(opened.edges).toEqual(woodDoc.edges);
  await settle(page);
  await page.screenshot({ path: test.info().outputPath('drop-wood.png') });

  // Ctrl+O opens a file chooser; the chosen file replaces the graph
  const marble = readFileSync('public/examples/marble.json');
  await page.locator('.tg-graph-canvas').focus();
  const chooser = await fileChooser(page, () => page.keyboard.press('Control+O'));
  await chooser.setFiles({ name: 'marble.json', mimeType: 'application/json', buffer: marble });
  await expect.poll(() => page.evaluate(() => (window as any).__texgraph.editor.doc.name)).toBe('Marble');
  expect(await docJson(page)).toBe(start);
});

test('ctrl+wheel (a trackpad pinch) zooms around the cursor; a two-finger scroll pans', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  const canvas = (await page.locator('.tg-graph-canvas').boundingBox())!;
  // whole pixels: wheel events carry the pointer's position rounded
  const at = { x: Math.round(canvas.x + canvas.width * 0.3), y: Math.round(canvas.y + canvas.height * 0.6) };
  const state = () =>
    page.evaluate(({ x, y }) => {
      const ed = (window as any).__texgraph.editor;
      const c = ed.camera,
        r = ed.canvas.element.getBoundingClientRect();
      return {
        zoom: c.zoom,
        cx: c.x,
        cy: c.y,
        wx: (x - r.left - c.width / 2) / c.zoom + c.x,
        wy: (y - r.top - c.height / 2) / c.zoom + c.y,
      };
    }, at);
  await page.mouse.move(at.x, at.y);
  const before = await state();
  // a pinch opening: Chromium sends ctrl+wheel with deltaY = -100 ln(scale)
  await page.keyboard.down('Control');
  for (let i = 0; i < 6; i++) await page.mouse.wheel(0, -8);
  await page.keyboard.up('Control');
  await expect.poll(async () => (await state()).zoom).toBeCloseTo(before.zoom * Math.exp(0.48), 4);
  const after = await state();
  // the point under the cursor stayed under it
  expect(after.wx).toBeCloseTo(before.wx, 3);
  expect(after.wy).toBeCloseTo(before.wy, 3);
  // a two-finger scroll (both axes, fractional pixels) pans by exactly the scroll, zoom unchanged
  await page.waitForTimeout(300);
  await page.mouse.wheel(30.5, -12.25);
  await expect.poll(async () => (await state()).cx).not.toBeCloseTo(after.cx, 3);
  const panned = await state();
  expect(panned.zoom).toBe(after.zoom);
  expect((panned.cx - after.cx) * after.zoom).toBeCloseTo(30.5, 3);
  expect((panned.cy - after.cy) * after.zoom).toBeCloseTo(-12.25, 3);
  // and a mouse wheel notch still zooms (out)
  await page.waitForTimeout(300);
  await page.mouse.wheel(0, 100);
  await expect.poll(async () => (await state()).zoom).toBeLessThan(panned.zoom * 0.9);
});

test('code boxes: a placeholder until the code is readable, real text from 9 px, an editor from 10 px', async ({
  page,
}) => {
  await page.goto('/');
  await settle(page);
  const font = await page.evaluate(() => (window as any).__texgraph.editor.layouts.get('stripes').code.font as number);
  for (const px of [5, 8.5, 9.6, 10.5, 13]) {
    const zoom = px / font;
    await page.evaluate((zoom) => {
      const ed = (window as any).__texgraph.editor;
      const l = ed.layouts.get('stripes');
      ed.setCamera({
        ...ed.camera,
        zoom,
        x: l.code.rect.x + l.code.rect.w / 2,
        y: l.code.rect.y + Math.min(l.code.rect.h / 2, ed.camera.height / zoom / 2 - 10),
      });
    }, zoom);
    await settle(page);
    await page.screenshot({ path: test.info().outputPath(`code-${px}px.png`) });
    await expect(page.locator('.tg-code[data-node="stripes"]')).toHaveCount(px >= 10 ? 1 : 0);
  }
  // mid zoom, the whole graph: labels and widget text only where readable, code boxes as placeholders
  for (const zoom of [0.5, 0.8, 1.1]) {
    await page.evaluate((zoom) => {
      const ed = (window as any).__texgraph.editor;
      ed.setCamera({ ...ed.camera, zoom, x: 700, y: 300 });
    }, zoom);
    await settle(page);
    await page.screenshot({ path: test.info().outputPath(`mid-zoom-${zoom}.png`) });
  }
});

test('a conversion pill between two cards close side by side is drawn over them, not hidden under the card', async ({
  page,
}) => {
  await page.goto('/');
  await settle(page);
  /** The graph canvas's pixel inside the Output card, level with the middle of the wire into its colour, with and without that wire. */
  const pixelBesideWire = (wired: boolean) =>
    page.evaluate(async (wired) => {
      const ed = (window as any).__texgraph.editor;
      const nodes = [
        { id: 'cell', type: 'noise/cellular3', position: [0, 0], params: {} },
        { id: 'out', type: 'output/surface', position: [0, 0], params: {} },
      ];
      ed.load({ format: 'texgraph/1', nodes, edges: [], groups: {} });
      // the Output card 10 units right of the cellular card: less than the float-to-vec4 pill is wide
      const w = ed.layouts.get('cell').rect.w;
      nodes[1].position = [w + 10, 0];
      const edges = wired
        ? [{ id: 'e', from: { node: 'cell', port: 'f2_minus_f1' }, to: { node: 'out', port: 'color' } }]
        : [];
      ed.load({ format: 'texgraph/1', nodes, edges, groups: {} });
      const a = ed.layouts.get('cell').outputs.find((p: any) => p.name === 'f2_minus_f1').socket;
      const b = ed.layouts.get('out').inputs.find((p: any) => p.name === 'color').socket;
      ed.setCamera({ ...ed.camera, zoom: 1.6, x: b.x, y: (a.y + b.y) / 2 });
      for (let i = 0; i < 3; i++) await new Promise((r) => requestAnimationFrame(() => r(null)));
      ed.canvas.drawNow();
      const c = ed.canvas.element as HTMLCanvasElement;
      const dpr = c.width / c.getBoundingClientRect().width;
      // 4 world units into the card, at the wire's middle (a symmetric cubic's midpoint is its ends' midpoint)
      const x = Math.round((ed.camera.width / 2 + 4 * ed.camera.zoom) * dpr),
        y = Math.round((ed.camera.height / 2) * dpr);
      return Array.from(c.getContext('2d')!.getImageData(x, y, 1, 1).data);
    }, wired);
  const bare = await pixelBesideWire(false);
  const wired = await pixelBesideWire(true);
  expect(wired, `card ${bare}, with the wire ${wired}`).not.toEqual(bare);
});
