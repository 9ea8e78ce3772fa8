/**
 * Cost checks on a 200-node graph in headless Chromium (SwiftShader, two shared cores): a
 * slider drag links and compiles nothing and redraws only the previews downstream of the
 * parameter; on a material graph the main preview's channel views link nothing either. The preview work per frame depends on the machine's speed: it is printed, not
 * asserted.
 */
import { readFileSync } from 'node:fs';
import { expect, test } from '@playwright/test';
import type { GraphDocument } from '../../src/graph/types';
import { MATERIAL_VIEWS } from '../../src/render/materialShading';
import { chainDoc } from './docs';
import { openHarness } from './openHarness';

test('a slider drag on a 200-node graph: 0 links, 0 compiles, only the previews downstream redrawn (frame work printed)', async ({
  page,
}) => {
  test.setTimeout(300_000);
  await openHarness(page);
  await page.evaluate(
    (withMain) => window.harness.setup({ shared: true, main: withMain }),
    process.env.PERF_MAIN !== '0',
  );
  const doc = chainDoc(196);
  expect(doc.nodes.length).toBe(200);
  // What a zoomed-out editor shows: 48 previews of 48 px.
  const shown = doc.nodes.filter((_, i) => i % 4 === 0).slice(0, 48);
  await page.evaluate((d) => window.harness.setDocument(d), doc);
  await page.evaluate(
    (r) => window.harness.show(r),
    shown.map((n) => ({ key: `|${n.id}`, path: [], node: n.id, size: 48, mode: 'slice' as const })),
  );
  const t0 = Date.now();
  await page.evaluate(() => window.harness.idle());
  const firstAll = Date.now() - t0;
  const initial = await page.evaluate(() => window.harness.progress());
  expect(initial.images.every((i) => i.version === 1 && i.errors === 0)).toBe(true);
  // Drag the b of an add near the start of the chain: everything downstream changes.
  const values = Array.from({ length: 30 }, (_, i) => 0.01 * i);
  const drag = await page.evaluate((v) => window.harness.dragParam('a8', 'b', v), values);
  const frames = [...drag.timing.recentMs].sort((a, b) => a - b);
  const p95 = frames[Math.floor(frames.length * 0.95)];
  const { recentMs: _, ...timing } = drag.timing;
  console.log(
    `[perf] 200 nodes, ${shown.length} previews: first render of all ${firstAll} ms; drag of 30 steps: preview work per frame p95 ${p95.toFixed(1)} ms, ${JSON.stringify({ ...drag, timing })}`,
  );
  expect(drag.links).toBe(0);
  expect(drag.compiles).toBe(0);
  const final = await page.evaluate(() => window.harness.progress());
  // Previews downstream of a8 were redrawn with the last value; those upstream were not.
  for (const image of final.images) {
    const index = image.node.startsWith('a') ? Number(image.node.slice(1)) : -1;
    if (index >= 8 || image.node === 'out') expect(image.version, image.node).toBeGreaterThan(1);
    else expect(image.version, image.node).toBe(1);
  }
});

test('a slider drag and the channel views on a material graph (rusted metal) link nothing in the main preview', async ({
  page,
}) => {
  test.setTimeout(300_000);
  await openHarness(page);
  // A small main preview: on SwiftShader a full-size frame of this material takes seconds.
  await page.addStyleTag({ content: '#main { width: 96px !important; height: 96px !important; }' });
  await page.evaluate(() => window.harness.setup({ shared: true }));
  const doc = JSON.parse(readFileSync('public/examples/rusted-metal.json', 'utf8')) as GraphDocument;
  await page.evaluate((d) => window.harness.setDocument(d), doc);
  await page.evaluate(
    (r) => window.harness.show(r),
    ['rough', 'output'].map((id) => ({ key: `|${id}`, path: [], node: id, size: 48, mode: 'slice' as const })),
  );
  await page.evaluate(() => window.harness.idle());
  const state = await page.evaluate(() => window.harness.mainState());
  expect(state.frames).toBeGreaterThan(0);
  expect(state.errors).toEqual([]);
  const drag = await page.evaluate(
    (v) => window.harness.dragParam('rough', 'b', v),
    Array.from({ length: 12 }, (_, i) => 0.9 - 0.05 * i),
  );
  console.log(`[perf] rusted metal, drag of 12 steps: ${JSON.stringify({ ...drag, timing: undefined })}`);
  expect(drag.links).toBe(0);
  expect(drag.compiles).toBe(0);
  // Every channel view is the same program with another tg_materialView: 0 links, a different picture.
  const views = await page.evaluate(async (list) => {
    const { device, main } = window.harness.internals();
    const before = device!.stats.programLinks;
    const sums: Record<string, number> = {};
    for (const view of list) {
      main!.setChannel(view);
      await window.harness.idle();
      const { data } = main!.readPixels();
      let sum = 0;
      for (let i = 0; i < data.length; i += 4) sum += data[i] + data[i + 1] + data[i + 2];
      sums[view] = sum;
    }
    return { links: device!.stats.programLinks - before, sums };
  }, MATERIAL_VIEWS);
  expect(views.links).toBe(0);
  expect(new Set(Object.values(views.sums)).size).toBeGreaterThanOrEqual(6);
});
