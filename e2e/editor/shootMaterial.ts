/**
 * Screenshots of the app with a material example in the main preview, lit and in two
 * channel views, on a solid and in 2D (a look at what a user sees):
 * `npx tsx e2e/editor/shootMaterial.ts OUTDIR [EXAMPLE]`.
 */
import { readFileSync } from 'node:fs';
import { openSession, waitForIdle } from './session';

const out = process.argv[2] ?? 'test-results/editor';
const example = process.argv[3] ?? 'rusted-metal';
const doc = JSON.parse(readFileSync(`public/examples/${example}.json`, 'utf8')) as unknown;
const s = await openSession();
try {
  await s.page.goto(s.url);
  await waitForIdle(s.page);
  await s.page.evaluate(
    (d) =>
      (
        window as unknown as {
          __texgraph: { app: { openText(t: string, what: string, trust: string): Promise<void> } };
        }
      ).__texgraph.app.openText(JSON.stringify(d), 'the example', 'trusted'),
    doc,
  );
  await waitForIdle(s.page, 300_000);
  await s.page.screenshot({ path: `${out}/material-app.png` });
  const errors = await s.page.evaluate(() =>
    (
      window as unknown as { __texgraph: { app: { session: { diagnostics: { all(): { message: string }[] } } } } }
    ).__texgraph.app.session.diagnostics
      .all()
      .map((d) => d.message),
  );
  console.log(errors.length ? `graph errors:\n${errors.join('\n')}` : 'no graph errors');
  // A clip, not an element screenshot: a software GPU's long frames keep the element from looking "stable".
  const clip = (await s.page.locator('.tg-main-preview').boundingBox())!;
  await s.page.screenshot({ path: `${out}/material-lit.png`, clip });
  for (const [shape, channel] of [
    ['sphere', 'roughness'],
    ['cube', 'normal'],
    ['2d', 'baseColor'],
    ['2d', 'shaded'],
  ] as const) {
    await s.page.click(`.tg-shapes [data-shape="${shape}"]`);
    await s.page.selectOption('.tg-channel', channel);
    const t0 = Date.now();
    await waitForIdle(s.page, 300_000);
    const t1 = Date.now();
    await s.page.screenshot({ path: `${out}/material-${shape}-${channel}.png`, clip, timeout: 180_000 });
    console.log(`${shape} ${channel}: idle after ${t1 - t0} ms, screenshot ${Date.now() - t1} ms`);
  }
  console.log(s.errors.length ? `page errors:\n${s.errors.join('\n')}` : 'no page errors');
} finally {
  await s.close();
}
