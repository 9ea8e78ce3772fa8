/** Page-side helpers for the editor e2e tests: read the app's state through window.__texgraph. */
import { expect, type BrowserContext, type FileChooser, type Page } from '@playwright/test';

/** Waits for the app, then for every preview to finish rendering. */
export async function settle(page: Page): Promise<void> {
  await page.waitForFunction(() => 'texgraph' in window || '__texgraph' in window, undefined, { timeout: 60_000 });
  await page.evaluate(async () => {
    const tg = (window as any).__texgraph;
    const frame = () => new Promise((r) => requestAnimationFrame(() => r(null)));
    for (let i = 0; i < 3; i++) {
      await frame();
      await tg.app.previews?.whenIdle();
      await tg.app.main?.whenIdle();
    }
    await frame();
  });
}

/** Pixels of the main preview. */
export async function mainPixels(page: Page): Promise<{ width: number; height: number; data: number[] }> {
  return page.evaluate(() => {
    const p = (window as any).__texgraph.app.main.readPixels();
    return { width: p.width, height: p.height, data: Array.from(p.data as Uint8ClampedArray) };
  });
}

/** Program links and shader compiles so far. */
export async function stats(page: Page): Promise<{ shaderCompiles: number; programLinks: number }> {
  return page.evaluate(() => (window as any).__texgraph.stats());
}

/** The document as JSON (nodes, edges, groups). */
/** Clicks Share link and opens the link it made in a new page of `context`, settled; the caller closes it. */
export async function openShareLink(page: Page, context: BrowserContext): Promise<Page> {
  await page.locator('[data-action=share]').click();
  await expect.poll(() => page.evaluate(() => location.hash)).toMatch(/^#g=/);
  const url = await page.evaluate(() => location.href);
  const other = await context.newPage();
  await other.goto(url);
  await settle(other);
  return other;
}

export async function docJson(page: Page): Promise<string> {
  return page.evaluate(() => {
    const d = (window as any).__texgraph.editor.doc;
    return JSON.stringify({ nodes: d.nodes, edges: d.edges, groups: d.groups });
  });
}

/** Page coordinates of a socket. */
export async function socket(
  page: Page,
  node: string,
  port: string,
  side: 'in' | 'out',
): Promise<{ x: number; y: number }> {
  return page.evaluate(
    ({ node, port, side }) => {
      const ed = (window as any).__texgraph.editor;
      const l = ed.layouts.get(node);
      if (!l) throw new Error(`no node ${node}`);
      const p = (side === 'in' ? l.inputs : l.outputs).find((x: { name: string }) => x.name === port);
      if (!p) throw new Error(`no ${side} port ${port} on ${node}`);
      const c = ed.camera;
      const r = ed.canvas.element.getBoundingClientRect();
      return {
        x: r.left + (p.socket.x - c.x) * c.zoom + c.width / 2,
        y: r.top + (p.socket.y - c.y) * c.zoom + c.height / 2,
      };
    },
    { node, port, side },
  );
}

/** Page coordinates of a world-space rectangle's point (fx, fy in [0, 1]) of a node part. */
export async function nodePart(
  page: Page,
  node: string,
  part: 'header' | 'code' | 'preview' | { widget: string },
  fx = 0.5,
  fy = 0.5,
): Promise<{ x: number; y: number }> {
  return page.evaluate(
    ({ node, part, fx, fy }) => {
      const ed = (window as any).__texgraph.editor;
      const l = ed.layouts.get(node);
      const rect =
        part === 'header'
          ? l.header
          : part === 'code'
            ? l.code.rect
            : part === 'preview'
              ? l.preview
              : l.widgets.find((w: { param: string }) => w.param === (part as { widget: string }).widget).rect;
      const c = ed.camera;
      const r = ed.canvas.element.getBoundingClientRect();
      const wx = rect.x + rect.w * fx,
        wy = rect.y + rect.h * fy;
      return { x: r.left + (wx - c.x) * c.zoom + c.width / 2, y: r.top + (wy - c.y) * c.zoom + c.height / 2 };
    },
    { node, part, fx, fy },
  );
}

/** Drags with the mouse from a to b in small steps, as a hand would. */
export async function drag(
  page: Page,
  a: { x: number; y: number },
  b: { x: number; y: number },
  modifiers: ('Shift' | 'Control')[] = [],
): Promise<void> {
  for (const m of modifiers) await page.keyboard.down(m);
  await page.mouse.move(a.x, a.y);
  await page.mouse.down();
  await page.mouse.move(a.x + (b.x - a.x) * 0.1, a.y + (b.y - a.y) * 0.1, { steps: 3 });
  await page.mouse.move(b.x, b.y, { steps: 12 });
  await page.mouse.up();
  for (const m of modifiers) await page.keyboard.up(m);
}

/** Fraction of pixels whose RGB differs by more than `tol` between two images. */
export function differing(a: { data: number[] }, b: { data: number[] }, tol = 6): number {
  let n = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    if (
      Math.abs(a.data[i] - b.data[i]) > tol ||
      Math.abs(a.data[i + 1] - b.data[i + 1]) > tol ||
      Math.abs(a.data[i + 2] - b.data[i + 2]) > tol
    )
      n++;
  }
  return n / (a.data.length / 4);
}

/** Standard deviation of luminance: a flat image has ~0, a texture much more. */
export function contrast(img: { data: number[] }): number {
  let s = 0,
    s2 = 0;
  const n = img.data.length / 4;
  for (let i = 0; i < img.data.length; i += 4) {
    const l = 0.3 * img.data[i] + 0.59 * img.data[i + 1] + 0.11 * img.data[i + 2];
    s += l;
    s2 += l * l;
  }
  return Math.sqrt(Math.max(0, s2 / n - (s / n) ** 2));
}

/**
 * The file chooser `open` shows. Waiting for it turns on the page's file-chooser
 * interception, which takes a round trip of its own: one evaluate after it makes sure it
 * is on before `open` runs (else, on a loaded machine, the chooser can open unseen).
 */
export async function fileChooser(page: Page, open: () => Promise<unknown>): Promise<FileChooser> {
  const chooser = page.waitForEvent('filechooser');
  await page.evaluate(() => 0);
  await open();
  return chooser;
}

/** Opens the app, then the example `file` of public/examples, settled. */
export async function openExample(page: Page, file: string): Promise<void> {
  await page.goto('/');
  await settle(page);
  await page.evaluate(async (file) => {
    const tg = (window as any).__texgraph;
    await tg.app.openText(await (await fetch(`/examples/${file}`)).text(), file);
  }, file);
  await settle(page);
}
