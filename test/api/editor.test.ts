/**
 * createEditor in Chromium: two editors on one page fill their elements and do not
 * interfere (documents, keys, events); the methods change the graph as one undo step
 * each and fire the events; errors come and go; PNG export; read-only; panels and theme;
 * the host page's styles stay as they were; destroy() leaves no listener, observer,
 * stylesheet, WebGL context or element behind.
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { TexgraphEditor } from '../../src/embed/TexgraphEditor';
import { openBrowser, type BrowserSession } from './browser';

declare global {
  interface Window {
    eds: Record<string, TexgraphEditor>;
    log: Record<string, string[]>;
  }
}

const ROOT = fileURLToPath(new URL('../../', import.meta.url));
const wood = JSON.parse(readFileSync(`${ROOT}public/examples/wood.json`, 'utf8')) as { nodes: { id: string; type: string }[] };
let session: BrowserSession;
let baseline: { listeners: string[]; observers: number; styles: number; contexts: number };

beforeAll(async () => {
  session = await openBrowser(ROOT, { viewport: { width: 800, height: 900 }, entries: ['test/api/pages/editor.html'] });
  await session.page.goto(`${session.url}test/api/pages/editor.html`);
  await session.page.waitForFunction(() => window.texgraphReady === true, undefined, { timeout: 60_000 });
  baseline = await session.page.evaluate(() => window.leaks());
  await session.page.evaluate(async (woodGraph) => {
    const { createEditor } = window.texgraph;
    window.eds = {
      a: createEditor(document.getElementById('a')!),
      b: createEditor(document.getElementById('b')!, { graph: woodGraph as never, theme: { accent: 'rgb(10, 200, 30)' } }),
    };
    window.log = { a: [], b: [] };
    for (const [name, ed] of Object.entries(window.eds)) {
      ed.on('change', (e) => window.log[name].push(`change:${e.origin}`));
      ed.on('compile', (e) => window.log[name].push(`compile:${e.source.length > 0}`));
      ed.on('selection', (e) => window.log[name].push(`selection:${e.nodes.length}`));
      ed.on('error', (e) => window.log[name].push(`error:${e.map((d) => d.node ?? d.code).join(',')}`));
    }
    await new Promise((res) => setTimeout(res, 300));
  }, wood);
}, 120_000);

afterAll(async () => session?.close());

const take = () => session.page.evaluate(() => window.log);
const clear = () => session.page.evaluate(() => (window.log = { a: [], b: [] }));

describe('createEditor (Chromium)', () => {
  it('fills its element, styles its own elements and leaves the host page alone', async () => {
    const r = await session.page.evaluate(() => {
      const rect = (el: Element) => {
        const q = el.getBoundingClientRect();
        return [Math.round(q.x), Math.round(q.y), Math.round(q.width), Math.round(q.height)];
      };
      const body = getComputedStyle(document.body);
      return {
        a: [rect(window.eds.a.element), rect(document.getElementById('a')!)],
        b: [rect(window.eds.b.element), rect(document.getElementById('b')!)],
        graphCanvas: rect(document.querySelector('#a .tg-graph-canvas')!),
        host: [body.fontFamily, body.color, body.backgroundColor, getComputedStyle(document.querySelector('.host-button')!).color],
        background: getComputedStyle(window.eds.a.element).backgroundColor,
        accent: [getComputedStyle(window.eds.a.element).getPropertyValue('--accent').trim(), getComputedStyle(window.eds.b.element).getPropertyValue('--accent').trim()],
        nodes: [window.eds.a.getGraph().nodes.length, window.eds.b.getGraph().nodes.length],
      };
    });
    expect(r.a[0]).toEqual(r.a[1]);
    expect(r.b[0]).toEqual(r.b[1]);
    expect(r.graphCanvas[2]).toBeGreaterThan(300);
    expect(r.host).toEqual(['serif', 'rgb(1, 2, 3)', 'rgb(250, 250, 250)', 'rgb(4, 5, 6)']);
    expect(r.background).toBe('rgb(29, 29, 31)');
    expect(r.accent).toEqual(['#4f72b8', 'rgb(10, 200, 30)']);
    expect(r.nodes[1]).toBe(wood.nodes.length);
    expect(await take()).toEqual({ a: ['compile:true'], b: ['compile:true'] });
  });

  it('methods change one editor, one undo step each, with change and compile events', async () => {
    await clear();
    const r = await session.page.evaluate(async () => {
      const a = window.eds.a;
      const nodes = a.getGraph().nodes.length;
      const turbulence = a.getGraph().nodes.find((n) => n.type === 'fractal/turbulence')!.id;
      const octaves = a.getGraph().nodes.find((n) => n.id === turbulence)!.params.octaves ?? null;
      const output = a.getGraph().nodes.find((n) => n.type === 'output/surface')!.id;
      const results = {
        set: a.setParameter(turbulence, 'octaves', 2),
        wrongValue: a.setParameter(turbulence, 'octaves', 'lots' as never),
        wrongNode: a.setParameter('nope', 'octaves', 1),
        added: a.addNode('noise/perlin3', { id: 'extra', position: [0, 400] }),
        unknownType: a.addNode('noise/nope'),
        wired: a.connect({ node: 'extra', port: 'out' }, { node: output, port: 'color' }),
        badWire: a.connect({ node: 'extra', port: 'nope' }, { node: output, port: 'color' }),
      };
      await new Promise((res) => setTimeout(res, 200));
      const edited = { nodes: a.getGraph().nodes.length - nodes, octaves: a.getGraph().nodes.find((n) => n.id === turbulence)!.params.octaves };
      const undone = [a.undo(), a.undo(), a.undo(), a.undo()];
      const restored = { nodes: a.getGraph().nodes.length - nodes, octaves: (a.getGraph().nodes.find((n) => n.id === turbulence)!.params.octaves ?? null) === octaves };
      const redone = a.redo();
      await new Promise((res) => setTimeout(res, 200));
      return { results, edited, undone, restored, redone };
    });
    expect(r.results.set).toEqual({ ok: true });
    expect(r.results.wrongValue).toMatchObject({ ok: false, message: expect.stringMatching(/octaves.*expected a number/) });
    expect(r.results.wrongNode).toMatchObject({ ok: false, message: expect.stringMatching(/no node "nope"/) });
    expect(r.results.added).toEqual({ ok: true, id: 'extra' });
    expect(r.results.unknownType).toMatchObject({ ok: false, message: expect.stringMatching(/no node type "noise\/nope"/) });
    expect(r.results.wired).toEqual({ ok: true });
    expect(r.results.badWire.ok).toBe(false);
    expect(r.edited).toEqual({ nodes: 1, octaves: 2 });
    expect(r.undone).toEqual([true, true, true, false]);
    expect(r.restored).toEqual({ nodes: 0, octaves: true });
    expect(r.redone).toBe(true);
    const log = await take();
    // The parameter change compiles nothing; the new wire does, and so do undo and redo of it.
    expect(log.a.filter((e) => e.startsWith('change:'))).toEqual(['change:edit', 'change:edit', 'change:edit', 'change:undo', 'change:undo', 'change:undo', 'change:redo']);
    expect(log.a.filter((e) => e.startsWith('compile:')).length).toBe(2);
    expect(log.b).toEqual([]);
  });

  it('keys go to the editor the user works in', async () => {
    await clear();
    const before = await session.page.evaluate(() => [window.eds.a.getGraph().nodes.length, window.eds.b.getGraph().nodes.length]);
    const box = (await session.page.locator('#b .tg-graph-canvas').boundingBox())!;
    await session.page.mouse.click(box.x + 6, box.y + box.height - 6);
    await session.page.keyboard.press('a');
    await session.page.keyboard.press('x');
    const after = await session.page.evaluate(() => [window.eds.a.getGraph().nodes.length, window.eds.b.getGraph().nodes.length]);
    expect(after[0]).toBe(before[0]);
    expect(after[1]).toBeLessThan(before[1]);
    const log = await take();
    expect(log.a).toEqual([]);
    expect(log.b).toContain('change:edit');
    expect(log.b.some((e) => /^selection:[1-9]/.test(e))).toBe(true);
    await session.page.evaluate(() => window.eds.b.undo());
  });

  it('reports errors on their node when they appear and an empty list when they are fixed', async () => {
    await clear();
    const r = await session.page.evaluate(async () => {
      const a = window.eds.a;
      const graph = a.getGraph();
      const output = graph.nodes.find((n) => n.type === 'output/surface')!.id;
      const code = { id: 'bad', type: 'code', position: [0, 600] as [number, number], params: {}, code: 'float f(vec3 p) { return p.x + q; }' };
      const edges = graph.edges.map((e) => (e.to.node === output && e.to.port === 'color' ? { ...e, from: { node: 'bad', port: 'out' } } : e));
      const broken = a.setGraph({ ...graph, nodes: [...graph.nodes, code], edges });
      const settle = async (last: string) => {
        for (let i = 0; i < 100 && window.log.a.filter((e) => e.startsWith('error:')).at(-1) !== last; i++) await new Promise((res) => setTimeout(res, 100));
      };
      await settle('error:bad');
      a.setGraph(graph);
      await settle('error:');
      const refused = a.setGraph('{"format": "texgraph/1"}');
      return { broken: broken.ok, refused: refused.ok ? null : refused.diagnostics[0].jsonPath };
    });
    expect(r.broken).toBe(true);
    expect(r.refused).toEqual(['nodes']);
    const errors = (await take()).a.filter((e) => e.startsWith('error:'));
    expect(errors).toEqual(['error:bad', 'error:']);
  });

  it('says what opening its graph warned about: options.graph, then each setGraph', async () => {
    const r = await session.page.evaluate(() => {
      const { createEditor } = window.texgraph;
      const graph = window.eds.a.getGraph();
      const plugin = { id: 'fromPlugin', type: 'plugin/sparkle', position: [0, 700] as [number, number], params: { glow: 2 } };
      const host = document.createElement('div');
      host.style.cssText = 'width: 400px; height: 300px';
      document.body.appendChild(host);
      const ed = createEditor(host, { graph: { ...graph, nodes: [...graph.nodes, plugin] } });
      const atOpen = ed.openDiagnostics.map((d) => ({ severity: d.severity, code: d.code, node: d.node, path: d.jsonPath }));
      const refused = ed.setGraph('{"format": "texgraph/1"}');
      const afterRefused = ed.openDiagnostics.length;
      ed.setGraph(graph);
      const afterClean = ed.openDiagnostics.length;
      const fresh = createEditor(host);
      const defaults = fresh.openDiagnostics.length;
      fresh.destroy();
      ed.destroy();
      host.remove();
      return { atOpen, refused: refused.ok, afterRefused, afterClean, defaults };
    });
    expect(r.atOpen).toEqual([{ severity: 'warning', code: 'unknown-node-type', node: 'fromPlugin', path: ['nodes', r.atOpen[0]?.path?.[1], 'type'] }]);
    // a refused setGraph leaves the graph, and what opening it said, as they were
    expect(r.refused).toBe(false);
    expect(r.afterRefused).toBe(1);
    expect(r.afterClean).toBe(0);
    expect(r.defaults).toBe(0);
  });

  it('exports a PNG of the requested size', async () => {
    const r = await session.page.evaluate(async () => {
      const blob = await window.eds.a.exportPNG({ width: 40, height: 30 });
      const bitmap = await createImageBitmap(blob);
      return { type: blob.type, size: [bitmap.width, bitmap.height] };
    });
    expect(r).toEqual({ type: 'image/png', size: [40, 30] });
  });

  it('looks like the app', async () => {
    await session.page.waitForTimeout(1500);
    await session.page.screenshot({ path: 'test-results/api/two-editors.png' });
  });

  it('a read-only editor without panels refuses every change, from methods and keys', async () => {
    const r = await session.page.evaluate(() => {
      const host = document.createElement('div');
      host.id = 'c';
      host.style.cssText = 'width: 400px; height: 300px';
      document.body.appendChild(host);
      const c = createEditorC();
      function createEditorC() {
        return window.texgraph.createEditor(host, { readOnly: true, panels: { preview: false, inspector: false } });
      }
      window.eds.c = c;
      const node = c.getGraph().nodes[1].id;
      return {
        set: c.setParameter(node, 'octaves', 3).ok,
        added: c.addNode('noise/perlin3').ok,
        undo: c.undo(),
        side: getComputedStyle(host.querySelector('.tg-main-preview')!).display,
        graphWidth: Math.round(host.querySelector('.tg-graph')!.getBoundingClientRect().width),
        nodes: c.getGraph().nodes.length,
      };
    });
    expect(r).toMatchObject({ set: false, added: false, undo: false, side: 'none', graphWidth: 400 });
    const box = (await session.page.locator('#c .tg-graph-canvas').boundingBox())!;
    await session.page.mouse.click(box.x + 6, box.y + box.height - 6);
    await session.page.keyboard.press('a');
    await session.page.keyboard.press('x');
    expect(await session.page.evaluate(() => window.eds.c.getGraph().nodes.length)).toBe(r.nodes);
  });

  it('destroy() removes everything: elements, listeners, observers, the stylesheet, the WebGL contexts', async () => {
    const r = await session.page.evaluate(() => {
      const during = window.leaks();
      for (const ed of Object.values(window.eds)) ed.destroy();
      let thrown = '';
      try {
        window.eds.a.getGraph();
        window.eds.a.undo();
      } catch (e) {
        thrown = (e as Error).message;
      }
      return { during, after: window.leaks(), left: document.querySelectorAll('.tg-embed, .tg-node-menu, canvas').length, thrown };
    });
    expect(r.during.styles).toBe(1);
    expect(r.during.observers).toBeGreaterThan(0);
    expect(r.during.contexts).toBe(3);
    expect(r.after).toEqual(baseline);
    expect(r.left).toBe(0);
    expect(r.thrown).toMatch(/destroyed; create a new one/);
    expect(session.errors).toEqual([]);
  });
});
