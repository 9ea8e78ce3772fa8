/** Takes screenshots of the app at a few zoom levels (a look at what a user sees): `npx tsx e2e/editor/shoot.ts OUTDIR`. */
import { openSession, waitForIdle } from './session';

const out = process.argv[2] ?? 'test-results/editor';
const s = await openSession();
try {
  await s.page.goto(s.url);
  await waitForIdle(s.page);
  await s.page.screenshot({ path: `${out}/app.png` });
  for (const [name, zoom] of [
    ['far', 0.3],
    ['mid', 0.75],
    ['close', 2.2],
    ['code', 4.5],
  ] as const) {
    await s.page.evaluate((z) => {
      const ed = (
        window as unknown as {
          __texgraph: {
            editor: {
              camera: { x: number; y: number; width: number; height: number };
              layouts: Map<
                string,
                {
                  rect: { x: number; y: number; w: number; h: number };
                  code: { rect: { x: number; y: number; w: number; h: number } } | null;
                }
              >;
              setCamera(c: unknown): void;
            };
          };
        }
      ).__texgraph.editor;
      const l = ed.layouts.get('stripes1');
      const target =
        z > 2 && l?.code
          ? { x: l.code.rect.x + l.code.rect.w / 2, y: l.code.rect.y + 20 }
          : z > 1 && l
            ? { x: l.rect.x + l.rect.w / 2, y: l.rect.y + l.rect.h / 2 }
            : { x: ed.camera.x, y: ed.camera.y };
      ed.setCamera({ ...ed.camera, zoom: z, ...target });
    }, zoom);
    await waitForIdle(s.page);
    await s.page.screenshot({ path: `${out}/zoom-${name}.png` });
  }
  console.log(s.errors.length ? `page errors:\n${s.errors.join('\n')}` : 'no page errors');
} finally {
  await s.close();
}
