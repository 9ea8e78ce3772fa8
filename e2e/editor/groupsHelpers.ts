/** Page helpers for the group e2e tests: coordinates of things at any depth, the palette, menus, wheel zoom. */
import { expect, type Page } from '@playwright/test';
import { drag } from './app';

type Path = readonly string[];
type Part = 'header' | 'preview' | 'inner' | 'code' | { widget: string };

/** Page coordinates of a world point of the graph at `path`. */
export async function worldToPage(page: Page, path: Path, x: number, y: number): Promise<{ x: number; y: number }> {
  return page.evaluate(
    ({ path, x, y }) => {
      const ed = (window as any).__texgraph.editor;
      const r = ed.screenRectOf({ x, y, w: 0, h: 0 }, path);
      const c = ed.canvas.element.getBoundingClientRect();
      return { x: c.left + r.x, y: c.top + r.y };
    },
    { path, x, y },
  );
}

/** Page coordinates of a point (fx, fy in [0, 1]) of a part of a node of the graph at `path`. */
export async function partAt(
  page: Page,
  path: Path,
  node: string,
  part: Part,
  fx = 0.5,
  fy = 0.5,
): Promise<{ x: number; y: number }> {
  return page.evaluate(
    ({ path, node, part, fx, fy }) => {
      const ed = (window as any).__texgraph.editor;
      const l = ed.layoutsAt(path).get(node);
      if (!l) throw new Error(`no node ${node} at ${path.join('/')}`);
      const rect =
        part === 'header'
          ? l.header
          : part === 'preview'
            ? l.preview
            : part === 'inner'
              ? l.inner
              : part === 'code'
                ? l.code.rect
                : l.widgets.find((w: { param: string }) => w.param === (part as { widget: string }).widget).rect;
      const r = ed.screenRectOf(rect, path);
      const c = ed.canvas.element.getBoundingClientRect();
      return { x: c.left + r.x + r.w * fx, y: c.top + r.y + r.h * fy };
    },
    { path, node, part, fx, fy },
  );
}

/** Page coordinates of a socket of a node of the graph at `path`. */
export async function socketAt(
  page: Page,
  path: Path,
  node: string,
  port: string,
  side: 'in' | 'out',
): Promise<{ x: number; y: number }> {
  return page.evaluate(
    ({ path, node, port, side }) => {
      const ed = (window as any).__texgraph.editor;
      const l = ed.layoutsAt(path).get(node);
      const p = (side === 'in' ? l.inputs : l.outputs).find((x: { name: string }) => x.name === port);
      if (!p) throw new Error(`no ${side} port ${port} on ${node}`);
      const r = ed.screenRectOf({ x: p.socket.x, y: p.socket.y, w: 0, h: 0 }, path);
      const c = ed.canvas.element.getBoundingClientRect();
      return { x: c.left + r.x, y: c.top + r.y };
    },
    { path, node, port, side },
  );
}

/** Drags a wire from an output to an input of the graph at `path`. */
export async function wire(
  page: Page,
  path: Path,
  from: string,
  fromPort: string,
  to: string,
  toPort: string,
): Promise<void> {
  await drag(page, await socketAt(page, path, from, fromPort, 'out'), await socketAt(page, path, to, toPort, 'in'));
  await expect
    .poll(
      () =>
        page.evaluate(
          ({ path, from, fromPort, to, toPort }) => {
            const ed = (window as any).__texgraph.editor;
            return ed
              .graphAt(path)
              .edges.some(
                (e: any) =>
                  e.from.node === from && e.from.port === fromPort && e.to.node === to && e.to.port === toPort,
              );
          },
          { path, from, fromPort, to, toPort },
        ),
      `wire ${from}.${fromPort} -> ${to}.${toPort}`,
    )
    .toBe(true);
}

/** Adds a node by searching the palette (Shift A) with the pointer at a world point of the root graph; returns its id. */
export async function addNode(page: Page, query: string, x: number, y: number, type: string): Promise<string> {
  const at = await worldToPage(page, [], x, y);
  await page.mouse.move(at.x, at.y);
  await page.keyboard.press('Shift+A');
  await expect(page.locator('.tg-palette')).toBeVisible();
  await page.keyboard.type(query, { delay: 15 });
  await page.keyboard.press('Enter');
  await expect(page.locator('.tg-palette')).toBeHidden();
  const id = await page.evaluate(() => (window as any).__texgraph.editor.active as string);
  expect(
    await page.evaluate((id) => (window as any).__texgraph.editor.doc.nodes.find((n: any) => n.id === id)?.type, id),
    `"${query}" adds ${type}`,
  ).toBe(type);
  return id;
}

/** Clicks a menu item of the menu bar. */
export async function menu(page: Page, title: string, item: string): Promise<void> {
  await page.locator(`.tg-menu-title[data-menu="${title}"]`).dispatchEvent('pointerdown');
  await page.locator('.tg-dropdown .tg-dropdown-item', { hasText: item }).first().click();
}

/** The group path the view is in and its zoom. */
export async function view(page: Page): Promise<{ path: string[]; zoom: number }> {
  return page.evaluate(() => {
    const ed = (window as any).__texgraph.editor;
    return { path: [...ed.viewPath], zoom: ed.camera.zoom };
  });
}

/** Wheels (one mouse notch at a time) over `target` until `done` holds; `target` is asked again after each notch. */
export async function wheelUntil(
  page: Page,
  target: () => Promise<{ x: number; y: number }>,
  deltaY: number,
  done: () => Promise<boolean>,
  max = 40,
): Promise<void> {
  for (let i = 0; i < max && !(await done()); i++) {
    const p = await target();
    await page.mouse.move(p.x, p.y);
    await page.mouse.wheel(0, deltaY);
    await page.waitForTimeout(50);
  }
  expect(await done(), 'the wheel got there').toBe(true);
}

/** Largest channel difference between two images of the same size. */
export function maxDifference(a: { data: number[] }, b: { data: number[] }): number {
  let m = 0;
  for (let i = 0; i < a.data.length; i++) m = Math.max(m, Math.abs(a.data[i] - b.data[i]));
  return m;
}
