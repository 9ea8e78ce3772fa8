/**
 * Where the time to the first preview goes, from navigation start: module loading, the
 * document, the app's construction, the first compile, program link and draw of a node
 * preview and of the main preview (User Timing marks, markOnce.ts). Loads the page in fresh
 * browser contexts after a warm-up load (the dev server transforms modules on first request)
 * and prints the median of each milestone. In the test suite each target loads once (it
 * checks that the previews come, and the figures are a glance); STARTUP_RUNS=5 gives figures
 * worth comparing.
 */
import { spawn } from 'node:child_process';
import { expect, test, type Browser } from '@playwright/test';
import { settle } from './app';

const MILESTONES = [
  'tg:main',
  'tg:document',
  'tg:app',
  'tg:main-compile',
  'tg:preview-compile',
  'tg:main-linked',
  'tg:preview-linked',
  'tg:preview-draw',
  'tg:preview-shown',
  'tg:main-shown',
];

async function load(browser: Browser, baseURL: string): Promise<Record<string, number>> {
  const context = await browser.newContext({ viewport: { width: 1440, height: 900 } });
  const page = await context.newPage();
  await page.goto(baseURL);
  await settle(page);
  const t = await page.evaluate((names) => {
    const out: Record<string, number> = {};
    for (const n of names) {
      const m = performance.getEntriesByName(n)[0];
      if (m) out[n] = m.startTime;
    }
    const scripts = performance
      .getEntriesByType('resource')
      .filter(
        (r) =>
          (r as PerformanceResourceTiming).initiatorType === 'script' ||
          r.name.endsWith('.js') ||
          r.name.includes('/src/'),
      );
    out['modules'] = scripts.length;
    out['modules loaded'] = Math.max(0, ...scripts.map((r) => (r as PerformanceResourceTiming).responseEnd));
    const app = (window as any).__texgraph.app;
    out['first preview (app)'] = app.firstPreviewMs ?? -1;
    if ('firstNodePreviewMs' in app) {
      out['main preview (app)'] = app.firstMainPreviewMs ?? -1;
      out['node preview (app)'] = app.firstNodePreviewMs ?? -1;
    }
    return out;
  }, MILESTONES);
  await context.close();
  return t;
}

/** Loads each target `n` times, interleaved so a change in the machine's load hits every target alike, and prints each milestone's median. */
async function compare(
  browser: Browser,
  targets: readonly [string, string][],
  n: number,
): Promise<Map<string, Record<string, number>[]>> {
  for (const [, url] of targets) await load(browser, url); // warm-up: the dev server transforms every module once
  const runs = new Map<string, Record<string, number>[]>(targets.map(([label]) => [label, []]));
  for (let i = 0; i < n; i++) for (const [label, url] of targets) runs.get(label)!.push(await load(browser, url));
  const keys = [
    'modules',
    'modules loaded',
    ...MILESTONES,
    'first preview (app)',
    'main preview (app)',
    'node preview (app)',
  ];
  for (const [label, rs] of runs) {
    console.log(`--- ${label} (ms from navigation start; ${n} loads, then the median)`);
    console.log(
      keys
        .map(
          (k) =>
            `${k.padEnd(22)} ${rs.map((r) => (r[k] ?? NaN).toFixed(0).padStart(6)).join(' ')}   median ${median(rs, k).toFixed(0)}`,
        )
        .join('\n'),
    );
  }
  return runs;
}

function median(rs: Record<string, number>[], k: string): number {
  const v = rs.map((r) => r[k] ?? NaN).sort((a, b) => a - b);
  return v.length % 2 ? v[(v.length - 1) / 2] : (v[v.length / 2 - 1] + v[v.length / 2]) / 2;
}

/**
 * STARTUP_URLS="before=http://...,after=http://..." compares builds served by `vite preview`,
 * loads interleaved so a change in the machine's load hits every build alike; STARTUP_RUNS
 * sets the loads per build (default 1). Without them: the dev server the test runner starts.
 */
test('first preview after load: where the time goes', async ({ browser, baseURL }) => {
  test.setTimeout(600_000);
  const targets = (process.env.STARTUP_URLS ?? `dev=${baseURL}`)
    .split(',')
    .map((t) => t.split('=') as [string, string]);
  const runs = await compare(browser, targets, Number(process.env.STARTUP_RUNS ?? 1));
  for (const rs of runs.values()) expect(median(rs, 'first preview (app)')).toBeGreaterThan(0);
});

/**
 * What `npm start` serves (scripts/start.mjs: the production build, rebuilt only when its
 * inputs changed, through `vite preview`) against the dev server (`npm run dev`): the
 * first main preview and the first node preview on screen, medians of STARTUP_RUNS loads
 * (default 1). Prints figures; asserts only that both previews appear.
 */
test('first preview after load: npm start (the build) against the dev server', async ({ browser, baseURL }) => {
  test.setTimeout(600_000);
  const port = Number(process.env.START_PORT ?? 4179);
  const server = spawn(process.execPath, ['scripts/start.mjs', '--no-open', '--port', String(port), '--strictPort'], {
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  let log = '';
  server.stdout.on('data', (d) => (log += d));
  server.stderr.on('data', (d) => (log += d));
  try {
    const url = `http://127.0.0.1:${port}/`;
    const t0 = Date.now();
    await expect
      .poll(
        async () =>
          fetch(url).then(
            (r) => r.ok,
            () => false,
          ),
        { timeout: 300_000, message: `scripts/start.mjs did not serve ${url}:\n${log}` },
      )
      .toBe(true);
    console.log(
      `npm start served the app after ${((Date.now() - t0) / 1000).toFixed(1)} s (${log.includes('up to date') ? 'build reused' : 'built first'})`,
    );
    const runs = await compare(
      browser,
      [
        ['npm start (build)', url],
        ['dev server', baseURL!],
      ],
      Number(process.env.STARTUP_RUNS ?? 1),
    );
    console.log(
      [...runs]
        .map(
          ([label, rs]) =>
            `${label}: first main preview ${median(rs, 'main preview (app)').toFixed(0)} ms, first node preview ${median(rs, 'node preview (app)').toFixed(0)} ms (medians)`,
        )
        .join('\n'),
    );
    for (const rs of runs.values()) {
      expect(median(rs, 'main preview (app)')).toBeGreaterThan(0);
      expect(median(rs, 'node preview (app)')).toBeGreaterThan(0);
    }
  } finally {
    server.kill('SIGTERM');
  }
});
