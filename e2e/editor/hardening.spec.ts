/**
 * Hardening in the app (issue 7): an autosave that does not open is kept and offered for
 * download; unknown node types open as placeholders; code from a link waits for Run code;
 * autosave failures are reported; a save cut short restores the last complete state; the
 * app recovers from a lost WebGL context; user strings render as text; files that do not
 * open leave the graph alone.
 */
import { readFileSync } from 'node:fs';
import { deflateRawSync } from 'node:zlib';
import { expect, test, type Page } from '@playwright/test';
import { contrast, differing, docJson, fileChooser, mainPixels, settle } from './app';

test.use({ viewport: { width: 1440, height: 900 } });

/** A document the parser refuses (a position that is not a number), as an autosave record. */
const BROKEN_DOC = {
  format: 'texgraph/1',
  name: 'My broken work',
  nodes: [
    { id: 'n1', type: 'noise/perlin3', position: ['left', 0], params: { scale: 4 } },
    { id: 'output1', type: 'output/surface', position: [300, 0], params: {} },
  ],
  edges: [],
  groups: {},
};
const BROKEN_VIEW = { x: 12, y: 34, zoom: 0.75 };

/** Writes an autosave record straight into IndexedDB (the app's schema), from a page of the app's origin that is not the app. */
async function seedAutosave(page: Page, record: unknown): Promise<void> {
  await page.goto('/examples.json');
  await page.evaluate(async (value) => {
    const db = await new Promise<IDBDatabase>((resolve, reject) => {
      const req = indexedDB.open('texgraph', 2);
      req.onupgradeneeded = () => {
        for (const s of ['states', 'meta', 'recovered'])
          if (!req.result.objectStoreNames.contains(s)) req.result.createObjectStore(s);
      };
      req.onsuccess = () => resolve(req.result);
      req.onerror = () => reject(req.error);
    });
    const tx = db.transaction(['states', 'meta'], 'readwrite');
    tx.objectStore('states').put(value, 'seeded');
    tx.objectStore('meta').put('seeded', 'current');
    await new Promise((resolve, reject) => {
      tx.oncomplete = resolve;
      tx.onerror = () => reject(tx.error);
    });
    db.close();
  }, record);
}

/** The text of the file a click downloads. */
async function downloaded(page: Page, click: () => Promise<void>): Promise<{ name: string; text: string }> {
  const [file] = await Promise.all([page.waitForEvent('download'), click()]);
  return { name: file.suggestedFilename(), text: readFileSync((await file.path())!, 'utf8') };
}

/** Waits until the autosave has written `n` states in this page. */
async function autosaved(page: Page, n = 1): Promise<void> {
  await page.evaluate(() => (window as any).__texgraph.app.autosave.flush());
  await expect.poll(() => page.evaluate(() => (window as any).__texgraph.app.autosave.saves)).toBeGreaterThanOrEqual(n);
}

test('an autosave that does not open is kept, says why, and stays downloadable byte for byte after later saves', async ({
  page,
}) => {
  await seedAutosave(page, { doc: BROKEN_DOC, view: BROKEN_VIEW, savedAt: Date.UTC(2026, 0, 2) });
  await page.goto('/');
  await settle(page);
  const notice = page.locator('[data-notice=recovered]');
  await expect(notice).toBeVisible();
  await expect(notice).toContainText('Your autosaved graph could not be opened');
  await expect(notice.locator('.tg-diagnostics code').first()).toContainText('nodes[0].position');
  await page.screenshot({ path: 'test-results/hardening/recovered-notice.png' });
  // the same bytes a careful user would have saved: the document with its view
  const expected = JSON.stringify({ ...BROKEN_DOC, view: BROKEN_VIEW }, null, 2);
  const first = await downloaded(page, () => notice.locator('button', { hasText: 'Download it' }).click());
  expect(first.name).toMatch(/\.texgraph\.json$/);
  expect(first.text).toBe(expected);
  // the app works on another graph and autosaves it over the "current" state
  const id = await page.evaluate(() => (window as any).__texgraph.editor.doc.nodes[0].id);
  await page.evaluate((n) => (window as any).__texgraph.editor.edits.relabel(n, 'after the failure', []), id);
  await autosaved(page);
  await page.reload();
  await settle(page);
  expect(
    await page.evaluate((n) => (window as any).__texgraph.editor.doc.nodes.find((x: any) => x.id === n)?.label, id),
  ).toBe('after the failure');
  await expect(page.locator('[data-notice=recovered]')).toHaveCount(0);
  // File > Recover unreadable autosave… still has it, unchanged
  await page.locator('.tg-menu-title', { hasText: 'File' }).dispatchEvent('pointerdown');
  await page.locator('.tg-dropdown-item[data-id=recover-autosave]').click();
  const dialog = page.locator('.tg-dialog');
  await expect(dialog).toContainText('nodes[0].position');
  const again = await downloaded(page, () => dialog.locator('button', { hasText: 'Download' }).first().click());
  expect(again.text).toBe(expected);
  // discarding it (confirmed) forgets it
  await dialog.locator('button', { hasText: 'Discard' }).first().click();
  await page
    .locator('.tg-dialog button', { hasText: /^Discard$/ })
    .last()
    .click();
  await expect
    .poll(() => page.evaluate(async () => (await (window as any).__texgraph.app.autosave.recovered()).length))
    .toBe(0);
});

/** A share-link hash for a document (deflate-raw, base64url: what the app writes). */
function shareHash(doc: unknown): string {
  return '#g=' + deflateRawSync(Buffer.from(JSON.stringify(doc))).toString('base64url');
}

/** Records every shader source the page hands to WebGL (before the app loads). */
async function recordShaderSources(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const seen: string[] = [];
    (window as any).__shaderSources = seen;
    const original = WebGL2RenderingContext.prototype.shaderSource;
    WebGL2RenderingContext.prototype.shaderSource = function (shader: WebGLShader, source: string) {
      seen.push(source);
      return original.call(this, shader, source);
    };
  });
}

const MARK = '0.123456';
const CODE = `vec4 tint(float x) {\n  return vec4(x * ${MARK} + 0.5, x, 1.0 - x, 1.0);\n}`;
/** noise -> code node "Tint" -> output; a ramp off the noise that needs no code. */
const CODE_DOC = {
  format: 'texgraph/1',
  name: 'Shared with code',
  nodes: [
    { id: 'noise', type: 'noise/perlin3', position: [0, 0], params: {} },
    { id: 'c1', type: 'code', label: 'Tint', code: CODE, position: [260, 0], params: {} },
    { id: 'output1', type: 'output/surface', position: [520, 0], params: {} },
  ],
  edges: [
    { id: 'e1', from: { node: 'noise', port: 'out' }, to: { node: 'c1', port: 'x' } },
    { id: 'e2', from: { node: 'c1', port: 'out' }, to: { node: 'output1', port: 'color' } },
  ],
  groups: {},
};

test('code nodes in a share link do not run before the user agrees: notice, Review code, Run code', async ({
  page,
}) => {
  await recordShaderSources(page);
  await page.goto('/' + shareHash(CODE_DOC));
  await settle(page);
  const notice = page.locator('[data-notice=code]');
  await expect(notice).toBeVisible();
  await expect(notice).toContainText('This graph contains 1 GLSL code node: Tint. Their code has not run.');
  expect(await page.evaluate(() => (window as any).__texgraph.editor.doc.name)).toBe('Shared with code');
  // nothing of the code reached WebGL; the noise preview (no code) did render
  const sources = () => page.evaluate(() => (window as any).__shaderSources as string[]);
  expect((await sources()).some((s) => s.includes(MARK))).toBe(false);
  expect((await sources()).length).toBeGreaterThan(0);
  const state = () =>
    page.evaluate(() => {
      const app = (window as any).__texgraph.app;
      const img = (k: string) => app.previews.get(k);
      return {
        noise: img('|noise')?.diagnostics.length ?? -1,
        noiseVersion: img('|noise')?.version ?? 0,
        code: (img('|c1')?.diagnostics ?? []).map((d: any) => d.code),
        main: app.main.lastError.map((d: any) => d.code),
        errors: (window as any).__texgraph.editor.errorsOf('c1').map((d: any) => d.message),
      };
    });
  // targets whose program would hold the code were refused before compiling: no link for them
  const stats = await page.evaluate(() => (window as any).__texgraph.stats());
  expect(stats.heldTargets).toBeGreaterThanOrEqual(3);
  const held = await state();
  expect(held.noise).toBe(0);
  expect(held.noiseVersion).toBeGreaterThan(0);
  expect(held.code).toContain('code-not-run');
  expect(held.main).toContain('code-not-run');
  expect(held.errors.join(' ')).toContain('code not run');
  // nothing was drawn yet, so the error line does not claim an earlier picture
  await expect(page.locator('.tg-main-error')).toContainText('Nothing to show yet — code not run');
  await page.screenshot({ path: 'test-results/hardening/code-held.png' });
  // Review code: the code node's code is on screen (read in the code overlay, which needs no GPU)
  await notice.locator('button', { hasText: 'Review code' }).click();
  await expect(page.locator('.cm-content').filter({ hasText: 'tint' }).first()).toBeVisible();
  expect((await sources()).some((s) => s.includes(MARK))).toBe(false);
  await page.screenshot({ path: 'test-results/hardening/code-review.png' });
  // Run code: now it compiles, and every preview renders
  await notice.locator('button', { hasText: 'Run code' }).click();
  await expect(notice).toHaveCount(0);
  await settle(page);
  expect((await sources()).some((s) => s.includes(MARK))).toBe(true);
  const ran = await state();
  expect(ran.code).toEqual([]);
  expect(ran.main).toEqual([]);
  const pixels = await mainPixels(page);
  expect(contrast(pixels)).toBeGreaterThan(5);
  await page.evaluate(() => (window as any).__texgraph.editor.view.frameAll(false));
  await settle(page);
  await page.screenshot({ path: 'test-results/hardening/code-ran.png' });
  // run once is run: a reload does not ask again
  await autosaved(page);
  await page.goto('/');
  await page.reload();
  await settle(page);
  expect(await page.evaluate(() => (window as any).__texgraph.editor.doc.name)).toBe('Shared with code');
  await expect(page.locator('[data-notice=code]')).toHaveCount(0);
  expect(await page.evaluate(() => (window as any).__texgraph.app.main.lastError.length)).toBe(0);
});

test('a reload keeps holding code that was never run; an example is trusted', async ({ page }) => {
  await recordShaderSources(page);
  await page.goto('/' + shareHash(CODE_DOC));
  await settle(page);
  await expect(page.locator('[data-notice=code]')).toBeVisible();
  await autosaved(page);
  await page.goto('/');
  await page.reload();
  await settle(page);
  expect(await page.evaluate(() => (window as any).__texgraph.editor.doc.name)).toBe('Shared with code');
  await expect(page.locator('[data-notice=code]')).toBeVisible();
  expect(
    await page.evaluate((m) => ((window as any).__shaderSources as string[]).some((s) => s.includes(m)), MARK),
  ).toBe(false);
  // an example with a code node runs at once
  await page.locator('.tg-menu-title', { hasText: 'Examples' }).dispatchEvent('pointerdown');
  await page.locator('.tg-dropdown-item[data-id="code-green-marble.json"]').click();
  await expect(page.locator('[data-notice=code]')).toHaveCount(0);
  await settle(page);
  expect(await page.evaluate(() => (window as any).__texgraph.app.main.lastError.length)).toBe(0);
});

/** A node of a type no library defines, with values and settings a newer version would use. */
const FUTURE = {
  id: 'fx',
  type: 'future/warp',
  label: 'Warp',
  position: [300, 0],
  params: { amount: 0.25, dir: [1, 0, 0] },
  settings: { quality: 'high' },
};
/** noise -> future/warp -> output.color; the noise has a preview that needs nothing unknown. */
const FUTURE_DOC = {
  format: 'texgraph/1',
  name: 'From a newer version',
  nodes: [
    { id: 'noise', type: 'noise/perlin3', position: [0, 0], params: {} },
    FUTURE,
    { id: 'output1', type: 'output/surface', position: [600, 0], params: {} },
  ],
  edges: [
    { id: 'e1', from: { node: 'noise', port: 'out' }, to: { node: 'fx', port: 'x' } },
    { id: 'e2', from: { node: 'fx', port: 'rgba' }, to: { node: 'output1', port: 'color' } },
  ],
  groups: {},
};

/** Opens a file through File > Open…. */
async function openFile(page: Page, name: string, text: string): Promise<void> {
  await page.locator('.tg-menu-title', { hasText: 'File' }).dispatchEvent('pointerdown');
  const chooser = await fileChooser(page, () => page.locator('.tg-dropdown-item', { hasText: 'Open…' }).click());
  await chooser.setFiles({ name, mimeType: 'application/json', buffer: Buffer.from(text) });
}

/** Drops a file on the app. */
async function dropFile(page: Page, name: string, text: string): Promise<void> {
  await page.evaluate(
    ({ name, text }) => {
      const dt = new DataTransfer();
      dt.items.add(new File([text], name, { type: 'application/json' }));
      document
        .querySelector('.tg-app')!
        .dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
    },
    { name, text },
  );
}

const nodeJson = (page: Page, id: string) =>
  page.evaluate((n) => JSON.stringify((window as any).__texgraph.editor.doc.nodes.find((x: any) => x.id === n)), id);

test('unknown node types open as placeholders: drawn, editable, never compiled, saved back unchanged', async ({
  page,
}) => {
  await page.goto('/');
  await settle(page);
  await openFile(page, 'future.texgraph.json', JSON.stringify(FUTURE_DOC));
  const notice = page.locator('[data-notice=placeholders]');
  await expect(notice).toBeVisible();
  await expect(notice).toContainText('future/warp');
  await settle(page);
  expect(await nodeJson(page, 'fx')).toBe(JSON.stringify(FUTURE));
  const state = await page.evaluate(() => {
    const app = (window as any).__texgraph.app;
    const ed = (window as any).__texgraph.editor;
    const l = ed.layouts.get('fx');
    return {
      noise: app.previews.get('|noise'),
      output: (app.previews.get('|output1')?.diagnostics ?? []).map((d: any) => d.message).join(' '),
      main: app.main.lastError.map((d: any) => d.message).join(' '),
      inputs: l.inputs.map((p: any) => `${p.name}:${p.type}`),
      outputs: l.outputs.map((p: any) => `${p.name}:${p.type}`),
      rows: l.placeholder.rows.map((r: any) => `${r.name}=${r.value}`),
      preview: l.preview,
    };
  });
  expect(state.noise.version).toBeGreaterThan(0);
  expect(state.noise.diagnostics).toEqual([]);
  expect(state.output).toContain('future/warp');
  expect(state.main).toContain('future/warp');
  expect(state.inputs).toEqual(['x:float']);
  expect(state.outputs).toEqual(['rgba:vec4']);
  expect(state.rows).toEqual(['amount=0.25', 'dir=(1, 0, 0)', 'quality="high"']);
  expect(state.preview).toBeNull();
  await page.evaluate(() => {
    const ed = (window as any).__texgraph.editor;
    const l = ed.layouts.get('fx');
    ed.setCamera({ ...ed.camera, x: l.rect.x + l.rect.w / 2, y: l.rect.y + l.rect.h / 2, zoom: 2.4 });
  });
  await settle(page);
  await page.evaluate(() => (window as any).__texgraph.editor.setSelection(['fx'], 'fx', []));
  await expect(page.locator('.tg-inspector-panel')).toContainText('future/warp');
  await page.screenshot({ path: 'test-results/hardening/placeholder.png' });
  // Save writes the node back unchanged
  const saved = await downloaded(page, () => page.keyboard.press('Control+S'));
  const file = JSON.parse(saved.text);
  expect(JSON.stringify(file.nodes.find((n: any) => n.id === 'fx'))).toBe(JSON.stringify(FUTURE));
  // ...and so does the autosave, through a reload
  await autosaved(page);
  await page.reload();
  await settle(page);
  expect(await nodeJson(page, 'fx')).toBe(JSON.stringify(FUTURE));
  await expect(page.locator('[data-notice=placeholders]')).toContainText('Your autosaved graph: 1 node has a type');
  // moved, relabelled, copied and deleted like any node
  await page.evaluate(() => {
    const ed = (window as any).__texgraph.editor;
    ed.store.dispatch({ ops: [{ kind: 'moveNode', scope: { kind: 'root' }, node: 'fx', position: [320, 40] }] });
    ed.edits.relabel('fx', 'Warp (newer)', []);
    ed.setSelection(['fx'], 'fx', []);
  });
  const moved = JSON.parse(await nodeJson(page, 'fx'));
  expect(moved.position).toEqual([320, 40]);
  expect(moved.label).toBe('Warp (newer)');
  expect(moved.params).toEqual(FUTURE.params);
  await page.locator('.tg-graph-canvas').focus();
  await page.evaluate(async () => {
    const ed = (window as any).__texgraph.editor;
    await ed.clipboard.copy();
    await ed.clipboard.paste();
  });
  const copies = await page.evaluate(() =>
    (window as any).__texgraph.editor.doc.nodes.filter((n: any) => n.type === 'future/warp').map((n: any) => n.params),
  );
  expect(copies).toEqual([FUTURE.params, FUTURE.params]);
  await page.evaluate(() => (window as any).__texgraph.editor.setSelection(['fx'], 'fx', []));
  await page.keyboard.press('Delete');
  expect(await nodeJson(page, 'fx')).toBeUndefined();
});

test('a broken file, a future format version (texgraph/9) and a dropped file with unknown types: only the last replaces the graph', async ({
  page,
}) => {
  await page.goto('/');
  await settle(page);
  const before = await docJson(page);
  for (const [name, text, expected] of [
    ['truncated.json', JSON.stringify(FUTURE_DOC).slice(0, 120), 'truncated.json could not be opened'],
    ['future-format.json', JSON.stringify({ ...FUTURE_DOC, format: 'texgraph/9' }), 'texgraph/9'],
  ] as const) {
    await dropFile(page, name, text);
    const dialog = page.locator('.tg-dialog');
    await expect(dialog).toBeVisible();
    await expect(dialog).toContainText(expected);
    await expect(dialog).toContainText('your current graph is unchanged');
    await dialog.locator('button', { hasText: 'Close' }).click();
    expect(await docJson(page)).toBe(before);
  }
  await dropFile(page, 'unknown-types.json', JSON.stringify(FUTURE_DOC));
  await expect(page.locator('[data-notice=placeholders]')).toBeVisible();
  expect(await nodeJson(page, 'fx')).toBe(JSON.stringify(FUTURE));
});

test('a quota error is reported, the graph stays open, and the next change is saved once there is room', async ({
  page,
}) => {
  await page.addInitScript(() => {
    const put = IDBObjectStore.prototype.put;
    IDBObjectStore.prototype.put = function (this: IDBObjectStore, ...args: Parameters<IDBObjectStore['put']>) {
      if ((window as any).__storageFull) throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
      return put.apply(this, args);
    };
  });
  await page.goto('/');
  await settle(page);
  await page.evaluate(() => ((window as any).__storageFull = true));
  const id = await page.evaluate(() => (window as any).__texgraph.editor.doc.nodes[0].id);
  await page.evaluate((n) => (window as any).__texgraph.editor.edits.relabel(n, 'unsaved work', []), id);
  await page.evaluate(() => (window as any).__texgraph.app.autosave.flush());
  const message = 'Autosave failed: storage is full. Your graph is still open: save it to a file with Ctrl+S.';
  await expect(page.locator('.tg-status-text')).toHaveText(message);
  await expect(page.locator('[data-notice=autosave]')).toContainText(message);
  await page.screenshot({ path: 'test-results/hardening/quota.png' });
  expect(JSON.parse((await nodeJson(page, id))!).label).toBe('unsaved work');
  // room again: the next change is written, and the notice goes
  await page.evaluate(() => ((window as any).__storageFull = false));
  await page.evaluate((n) => (window as any).__texgraph.editor.edits.relabel(n, 'saved at last', []), id);
  await autosaved(page);
  await expect(page.locator('[data-notice=autosave]')).toHaveCount(0);
  await page.reload();
  await settle(page);
  expect(JSON.parse((await nodeJson(page, id))!).label).toBe('saved at last');
});

test('a save cut short (its transaction never commits, as when the tab dies) restores the last complete state', async ({
  page,
  context,
}) => {
  await page.goto('/');
  await settle(page);
  const id = await page.evaluate(() => (window as any).__texgraph.editor.doc.nodes[0].id);
  await page.evaluate((n) => (window as any).__texgraph.editor.edits.relabel(n, 'complete', []), id);
  await autosaved(page);
  const complete = await docJson(page);
  // the next save's records are queued, then the transaction is aborted before it commits
  await page.evaluate(() => {
    const put = IDBObjectStore.prototype.put;
    (window as any).__put = put;
    IDBObjectStore.prototype.put = function (this: IDBObjectStore, ...args: Parameters<IDBObjectStore['put']>) {
      const req = put.apply(this, args);
      if (this.name === 'meta') this.transaction.abort();
      return req;
    };
  });
  await page.evaluate((n) => (window as any).__texgraph.editor.edits.relabel(n, 'cut short', []), id);
  await page.evaluate(() => (window as any).__texgraph.app.autosave.flush());
  await expect.poll(() => page.evaluate(() => (window as any).__texgraph.app.autosave.failures)).toBe(1);
  const reopen = async () => {
    const p = await context.newPage();
    await p.goto('/');
    await settle(p);
    const json = JSON.parse(await docJson(p));
    await p.close();
    return json;
  };
  // the same document (key order aside: reading a file puts keys in the schema's order)
  expect(await reopen()).toEqual(JSON.parse(complete));
  // and a tab closed while a write is in flight: the next start has one whole state, the old or the new
  await page.evaluate((n) => {
    IDBObjectStore.prototype.put = (window as any).__put;
    const tg = (window as any).__texgraph;
    tg.editor.edits.relabel(n, 'in flight', []);
    void tg.app.autosave.flush();
  }, id);
  await page.close({ runBeforeUnload: false });
  const last = await reopen();
  const label = last.nodes[0].label;
  expect(['complete', 'in flight']).toContain(label);
  expect({
    ...last,
    nodes: last.nodes.map((n: any, i: number) => (i === 0 ? { ...n, label: 'complete' } : n)),
  }).toEqual(JSON.parse(complete));
});

test('after a lost WebGL context every preview renders again, the graph is unchanged and the editor works', async ({
  page,
}) => {
  await page.goto('/');
  await settle(page);
  const pictures = () =>
    page.evaluate(() => {
      const app = (window as any).__texgraph.app;
      const out: Record<string, number[]> = {};
      for (const n of (window as any).__texgraph.editor.doc.nodes) {
        const img = app.previews.get(`|${n.id}`);
        if (!img) continue;
        const c = document.createElement('canvas');
        c.width = 24;
        c.height = 24;
        const g = c.getContext('2d')!;
        g.drawImage(img.source, 0, 0, 24, 24);
        out[n.id] = Array.from(g.getImageData(0, 0, 24, 24).data);
      }
      return out;
    });
  const before = await pictures();
  const main = await mainPixels(page);
  const doc = await docJson(page);
  expect(Object.keys(before).length).toBeGreaterThan(5);
  await page.evaluate(async () => {
    const device = (window as any).__texgraph.app.device;
    const lose = device.gl.getExtension('WEBGL_lose_context');
    lose.loseContext();
    await new Promise((r) => setTimeout(r, 300));
    if (!device.lost) throw new Error('the context did not go');
    lose.restoreContext();
    for (let i = 0; i < 100 && device.lost; i++) await new Promise((r) => setTimeout(r, 50));
  });
  await settle(page);
  const after = await pictures();
  expect(Object.keys(after).sort()).toEqual(Object.keys(before).sort());
  for (const id of Object.keys(before))
    expect(differing({ data: after[id] }, { data: before[id] }), id).toBeLessThan(0.02);
  expect(differing(await mainPixels(page), main)).toBeLessThan(0.02);
  expect(await docJson(page)).toBe(doc);
  // still usable: a parameter edit re-renders that preview
  const noise = await page.evaluate(
    () =>
      (window as any).__texgraph.editor.doc.nodes.find(
        (n: any) => n.type === 'noise/perlin3' || n.type === 'fractal/turbulence',
      )?.id,
  );
  const v0 = await page.evaluate((n) => (window as any).__texgraph.app.previews.get(`|${n}`).version, noise);
  await page.evaluate((n) => {
    const ed = (window as any).__texgraph.editor;
    const node = ed.doc.nodes.find((x: any) => x.id === n);
    const name = Object.keys(node.params).find((k) => typeof node.params[k] === 'number') ?? 'octaves';
    ed.edits.setParam(n, name, (typeof node.params[name] === 'number' ? node.params[name] : 2) + 1, []);
  }, noise);
  await settle(page);
  expect(
    await page.evaluate((n) => (window as any).__texgraph.app.previews.get(`|${n}`).version, noise),
  ).toBeGreaterThan(v0);
});

const PAYLOAD = '<img src=x onerror="window.__pwned=1">';

test('labels, group and port names and file names render as text, never as HTML', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  const imgs = () =>
    page.evaluate(() => ({ imgs: document.querySelectorAll('img').length, pwned: (window as any).__pwned ?? null }));
  const doc = {
    format: 'texgraph/1',
    name: PAYLOAD,
    nodes: [
      { id: 'n1', type: 'noise/perlin3', label: PAYLOAD, position: [0, 0], params: {} },
      { id: 'g1', type: 'group', group: 'G', label: PAYLOAD, position: [260, 0], params: {} },
      { id: 'output1', type: 'output/surface', position: [560, 0], params: {} },
    ],
    edges: [{ id: 'e1', from: { node: 'n1', port: 'out' }, to: { node: 'g1', port: PAYLOAD } }],
    groups: {
      G: {
        id: 'G',
        name: PAYLOAD,
        inputs: [{ name: PAYLOAD, type: 'float' }],
        outputs: [{ name: 'y', type: 'float' }],
        nodes: [
          { id: 'i', type: 'group/input', position: [0, 0], params: {} },
          { id: 'o', type: 'group/output', position: [300, 0], params: {} },
        ],
        edges: [{ id: 'a', from: { node: 'i', port: PAYLOAD }, to: { node: 'o', port: 'y' } }],
      },
    },
  };
  expect(
    await page.evaluate(({ text, name }) => (window as any).__texgraph.app.openText(text, name), {
      text: JSON.stringify(doc),
      name: `${PAYLOAD}.json`,
    }),
  ).toBe(true);
  await settle(page);
  await expect(page.locator('.tg-status-text')).toContainText(PAYLOAD);
  await expect(page.locator('.tg-docname')).toHaveText(PAYLOAD);
  // the inspector of the labelled node and of the group node (its name and ports)
  await page.evaluate(() => (window as any).__texgraph.editor.setSelection(['n1'], 'n1', []));
  await expect(page.locator('.tg-inspector-panel')).toContainText('Perlin');
  await page.evaluate(() => (window as any).__texgraph.editor.setSelection(['g1'], 'g1', []));
  await expect(page.locator('.tg-inspector-panel input').first()).toBeVisible();
  expect(await imgs()).toEqual({ imgs: 0, pwned: null });
  // the breadcrumb inside the group, My nodes in the palette, the menus
  await page.evaluate(() => (window as any).__texgraph.editor.groups.enter(['g1']));
  await expect(page.locator('.tg-breadcrumb')).toContainText(PAYLOAD);
  await page.evaluate(() => (window as any).__texgraph.app.saveGroup((window as any).__texgraph.editor.doc.groups.G));
  await page.locator('.tg-graph-canvas').focus();
  await page.keyboard.press('Shift+A');
  await expect(page.locator('.tg-palette')).toBeVisible();
  await page.keyboard.type('img');
  await expect(page.locator('.tg-palette')).toContainText(PAYLOAD);
  await page.keyboard.press('Escape');
  for (const menu of ['File', 'Edit', 'Examples']) {
    await page.locator('.tg-menu-title', { hasText: menu }).dispatchEvent('pointerdown');
    await page.keyboard.press('Escape');
  }
  expect(await imgs()).toEqual({ imgs: 0, pwned: null });
  // a dialog naming the file, and notices
  const refused = page.evaluate(
    (name) => (window as any).__texgraph.app.openText('{"format":', name),
    `${PAYLOAD}.json`,
  );
  await expect(page.locator('.tg-dialog')).toContainText(`${PAYLOAD}.json could not be opened`);
  await page.screenshot({ path: 'test-results/hardening/payload.png' });
  await page.locator('.tg-dialog button', { hasText: 'Close' }).click();
  expect(await refused).toBe(false);
  await page.evaluate(({ text, name }) => (window as any).__texgraph.app.openText(text, name), {
    text: JSON.stringify({
      ...FUTURE_DOC,
      nodes: FUTURE_DOC.nodes.map((n) => (n.id === 'fx' ? { ...n, type: PAYLOAD.replace(/[^a-z]/g, '') } : n)),
    }),
    name: PAYLOAD,
  });
  await expect(page.locator('[data-notice=placeholders]')).toContainText(PAYLOAD);
  await page.waitForTimeout(300);
  expect(await imgs()).toEqual({ imgs: 0, pwned: null });
});

test('pasted code nodes from elsewhere wait for Run code; duplicating the graph’s own code does not', async ({
  page,
}) => {
  await recordShaderSources(page);
  await page.goto('/');
  await settle(page);
  const clip = { format: 'texgraph/clipboard', nodes: [CODE_DOC.nodes[1]], edges: [] };
  await page.evaluate((text) => (window as any).__texgraph.editor.clipboard.paste(text), JSON.stringify(clip));
  const notice = page.locator('[data-notice=code]');
  await expect(notice).toContainText('The pasted nodes contain 1 GLSL code node: Tint. Their code has not run.');
  const pasted = await page.evaluate(
    () => (window as any).__texgraph.editor.doc.nodes.find((n: any) => n.type === 'code').id,
  );
  await page.evaluate((id) => (window as any).__texgraph.editor.setSelection([id], id, []), pasted);
  await settle(page);
  expect(
    await page.evaluate((m) => ((window as any).__shaderSources as string[]).some((s) => s.includes(m)), MARK),
  ).toBe(false);
  await notice.locator('button', { hasText: 'Run code' }).click();
  await settle(page);
  expect(
    await page.evaluate((m) => ((window as any).__shaderSources as string[]).some((s) => s.includes(m)), MARK),
  ).toBe(true);
  // the same code pasted again is already the user's: no notice
  await page.evaluate((text) => (window as any).__texgraph.editor.clipboard.paste(text), JSON.stringify(clip));
  await expect
    .poll(() =>
      page.evaluate(() => (window as any).__texgraph.editor.doc.nodes.filter((n: any) => n.type === 'code').length),
    )
    .toBe(2);
  await expect(notice).toHaveCount(0);
  // a file dropped with code in a group definition is held back too
  const grouped = {
    ...CODE_DOC,
    nodes: [
      CODE_DOC.nodes[0],
      { id: 'g1', type: 'group', group: 'G', position: [260, 0], params: {} },
      CODE_DOC.nodes[2],
    ],
    edges: [{ id: 'e2', from: { node: 'g1', port: 'y' }, to: { node: 'output1', port: 'color' } }],
    groups: {
      G: {
        id: 'G',
        name: 'Tinted',
        inputs: [],
        outputs: [{ name: 'y', type: 'vec4' }],
        nodes: [
          { ...CODE_DOC.nodes[0] },
          { ...CODE_DOC.nodes[1], code: CODE.replace(MARK, '0.654321') },
          { id: 'o', type: 'group/output', position: [500, 0], params: {} },
        ],
        edges: [
          { id: 'a', from: { node: 'noise', port: 'out' }, to: { node: 'c1', port: 'x' } },
          { id: 'b', from: { node: 'c1', port: 'out' }, to: { node: 'o', port: 'y' } },
        ],
      },
    },
  };
  await dropFile(page, 'grouped.texgraph.json', JSON.stringify(grouped));
  await expect(notice).toContainText('This graph contains 1 GLSL code node: Tint (in group Tinted).');
  await settle(page);
  expect(
    await page.evaluate(() => ((window as any).__shaderSources as string[]).some((s) => s.includes('0.654321'))),
  ).toBe(false);
  expect(await page.evaluate(() => (window as any).__texgraph.app.main.lastError[0]?.code)).toBe('code-not-run');
});

test('My nodes imported with a node of an unknown type: imported, the placeholder named', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  const file = {
    format: 'texgraph/nodes',
    nodes: [
      {
        id: 'mynode-x',
        name: 'Warped noise',
        version: 1,
        savedAt: 1,
        root: 'W',
        groups: {
          W: {
            id: 'W',
            name: 'Warped noise',
            inputs: [],
            outputs: [{ name: 'y', type: 'vec4' }],
            nodes: [{ ...FUTURE }, { id: 'o', type: 'group/output', position: [400, 0], params: {} }],
            edges: [{ id: 'b', from: { node: 'fx', port: 'rgba' }, to: { node: 'o', port: 'y' } }],
          },
        },
      },
    ],
  };
  await page.evaluate(
    (text) => (window as any).__texgraph.app.importMyNodesText(text, 'nodes.json'),
    JSON.stringify(file),
  );
  await expect(page.locator('[data-notice=my-nodes-import]')).toContainText('unknown type "future/warp"');
  expect(await page.evaluate(() => (window as any).__texgraph.app.myNodes.all.map((n: any) => n.name))).toEqual([
    'Warped noise',
  ]);
});

test('a share link opened over the autosaved graph sets that graph aside: Open it again brings it back', async ({
  page,
}) => {
  await page.goto('/');
  await settle(page);
  const id = await page.evaluate(() => (window as any).__texgraph.editor.doc.nodes[0].id);
  await page.evaluate((n) => (window as any).__texgraph.editor.edits.relabel(n, 'my own work', []), id);
  await autosaved(page);
  const mine = JSON.parse(await docJson(page));
  // a link opened in a new page load (a hash change alone opens nothing)
  await page.goto('/' + shareHash(CODE_DOC));
  await page.reload();
  await settle(page);
  expect(await page.evaluate(() => (window as any).__texgraph.editor.doc.name)).toBe('Shared with code');
  const notice = page.locator('[data-notice=recovered]');
  await expect(notice).toContainText('The shared link opened in place of your autosaved graph “Marble”, which is kept');
  // the link's graph is autosaved now; the user's own is still there
  await autosaved(page);
  await notice.locator('button', { hasText: 'Open it again' }).click();
  await expect.poll(async () => JSON.parse(await docJson(page))).toEqual(mine);
  await expect(page.locator('[data-notice=code]')).toHaveCount(0);
  await page.locator('.tg-menu-title', { hasText: 'File' }).dispatchEvent('pointerdown');
  await page.locator('.tg-dropdown-item[data-id=recover-autosave]').click();
  await expect(page.locator('.tg-dialog')).toContainText('set aside when a shared link opened in its place');
});
