/**
 * Code nodes at the size people paste, in the editor (figures printed, not timed
 * assertions): a graph with a 2,000-line code node opens and previews; typing one
 * character in the node's code editor gives an updated node preview (the figure includes
 * the overlay's 150 ms commit delay), and the keystroke's own main-thread work (CodeMirror
 * and what texgraph does synchronously with it) is read from the Event Timing API, which
 * reports only events of 16 ms or more. Then the same with a 10,000-line node.
 */
import { expect, test, type Page } from '@playwright/test';
import { settle } from './app';

test.use({ viewport: { width: 1440, height: 900 } });

function longCode(lines: number): string {
  const body = Array.from({ length: lines - 5 }, () => '    s = s * 0.999 + 0.0005;');
  return [
    '// a long code node',
    'float vein(vec3 position, float sharpness) {',
    '    float s = sin(position.x * 8.0);',
    ...body,
    '    return pow(1.0 - abs(s), sharpness);',
    '}',
  ].join('\n');
}

async function loadBig(page: Page, lines: number): Promise<number> {
  return page.evaluate((code) => {
    const t0 = performance.now();
    (window as any).__texgraph.editor.load({
      format: 'texgraph/1',
      name: 'Big code',
      nodes: [
        { id: 'pos', type: 'input/position', position: [-300, 0], params: {} },
        { id: 'big', type: 'code', position: [0, 0], params: { sharpness: 4 }, code },
        { id: 'out', type: 'output/surface', position: [300, 0], params: {} },
      ],
      edges: [
        { id: 'e1', from: { node: 'pos', port: 'out' }, to: { node: 'big', port: 'position' } },
        { id: 'e2', from: { node: 'big', port: 'out' }, to: { node: 'out', port: 'color' } },
      ],
      groups: {},
    });
    return performance.now() - t0;
  }, longCode(lines));
}

/** Types one character at the end of the code's first line (a comment); resolves with the figures. */
async function typeOne(page: Page): Promise<{ preview: number; longestEvent: number | null; text: string }> {
  await page.evaluate(() => {
    const w = window as any;
    w.__keyEvents = [];
    new PerformanceObserver((list) => {
      for (const e of list.getEntries() as any[])
        if (['keydown', 'keypress', 'beforeinput', 'input', 'keyup'].includes(e.name))
          w.__keyEvents.push(e.processingEnd - e.processingStart);
    }).observe({ type: 'event', durationThreshold: 16 } as PerformanceObserverInit);
    const before = w.__texgraph.stats();
    w.__typed = new Promise((resolve, reject) => {
      window.addEventListener(
        'keydown',
        () => {
          const t0 = performance.now();
          const poll = () => {
            const s = w.__texgraph.stats();
            if (s.programLinks > before.programLinks && s.draws > before.draws) resolve(performance.now() - t0);
            else if (performance.now() - t0 > 60_000)
              reject(
                new Error(
                  `no updated preview 60 s after the key: stats before ${JSON.stringify(before)}, now ${JSON.stringify(s)}`,
                ),
              );
            else requestAnimationFrame(poll);
          };
          requestAnimationFrame(poll);
        },
        { once: true, capture: true },
      );
    });
  });
  await page.keyboard.press('x');
  const preview = (await page.evaluate(() => (window as any).__typed)) as number;
  await settle(page);
  const events = (await page.evaluate(() => (window as any).__keyEvents)) as number[];
  const text = (await page.evaluate(
    () => (window as any).__texgraph.editor.doc.nodes.find((n: any) => n.id === 'big').code,
  )) as string;
  return { preview, longestEvent: events.length ? Math.max(...events) : null, text };
}

for (const lines of [2000, 10000]) {
  test(`a ${lines}-line code node: opens, previews, and typing one character updates the node preview (figures)`, async ({
    page,
  }) => {
    test.setTimeout(600_000);
    await page.goto('/');
    await settle(page);
    const loadMs = await loadBig(page, lines);
    const t0 = Date.now();
    await settle(page);
    const firstPreview = Date.now() - t0;
    expect(await page.evaluate(() => (window as any).__texgraph.editor.doc.nodes.length)).toBe(3);
    const codeEditor = page.locator('.tg-code[data-node="big"]');
    await page.evaluate(() => (window as any).__texgraph.editor.view.zoomToCode('big', true, []));
    await expect(codeEditor).toBeVisible({ timeout: 60_000 });
    await settle(page);
    await codeEditor.locator('.cm-content').focus();
    await page.keyboard.press('Control+Home');
    await page.keyboard.press('End');
    const runs: { preview: number; longestEvent: number | null }[] = [];
    let text = '';
    for (let i = 0; i < 3; i++) {
      const r = await typeOne(page);
      runs.push(r);
      text = r.text;
    }
    // Every keystroke reached the document; each one linked a new program and drew it (typeOne waits for both).
    expect(text.split('\n')[0]).toBe('// a long code nodexxx');
    const previews = runs.map((r) => r.preview.toFixed(0)).join(', ');
    const events = runs.map((r) => (r.longestEvent === null ? '<16' : r.longestEvent.toFixed(1))).join(', ');
    console.log(
      `${lines}-line code node: load ${loadMs.toFixed(0)} ms, first previews settled ${firstPreview} ms; typing one character -> updated preview ${previews} ms (150 ms of it the commit delay); longest key-event processing ${events} ms`,
    );
  });
}
