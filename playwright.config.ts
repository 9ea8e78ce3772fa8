/**
 * End-to-end tests in Debian's Chromium (docs/architecture.md): `npm run e2e`, or
 * `npx playwright test e2e/render` for one folder. Vite serves the repository without HMR
 * (e2e/vite.config.ts); specs open the app or a harness page and check read-back pixels.
 */
import { defineConfig } from '@playwright/test';
import { CHROMIUM_ARGS, CHROMIUM_EXECUTABLE } from './e2e/chromium';

const PORT = Number(process.env.E2E_PORT ?? 5179);
const TIMED = ['**/perf.spec.ts', '**/panLayer.spec.ts'];

export default defineConfig({
  testDir: 'e2e',
  testMatch: '**/*.spec.ts',
  // Two browsers at a time: a test waits on frames, previews and the dev server as much as
  // it computes (on two cores the suite took 9.9 min against 12.1 with one). What depends on
  // timing needs the machine to itself: the figures of perf.spec.ts, and the pan layer's
  // spec, whose drags rest (250 ms without a move) when a loaded machine stalls a step.
  // `npm test` runs that project on its own, after the others (`--project=e2e`, then
  // `--project=timed`).
  workers: 2,
  projects: [
    { name: 'e2e', testIgnore: TIMED },
    { name: 'timed', testMatch: TIMED, workers: 1 },
  ],
  timeout: 120_000,
  expect: { timeout: 30_000 },
  outputDir: 'test-results/e2e',
  reporter: [['list']],
  use: {
    baseURL: `http://127.0.0.1:${PORT}`,
    browserName: 'chromium',
    launchOptions: { executablePath: CHROMIUM_EXECUTABLE, args: [...CHROMIUM_ARGS] },
    viewport: { width: 900, height: 520 },
  },
  webServer: {
    // --bypass-lock: Vite allows one dev server per project, and a developer's may be running.
    command: `VITE_CONFIG_NATIVE_IGNORE_WARNING=true npx vite --config e2e/vite.config.ts --port ${PORT} --strictPort --host 127.0.0.1 --bypass-lock`,
    url: `http://127.0.0.1:${PORT}/`,
    reuseExistingServer: !process.env.CI,
    timeout: 120_000,
  },
});
