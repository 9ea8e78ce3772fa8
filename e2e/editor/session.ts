/**
 * An app session for the editor's e2e checks: Vite serving the repository, Debian's
 * Chromium (docs/architecture.md, "Browser tests": WebGL2 on SwiftShader) with a fresh profile, one page.
 */
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium, type BrowserContext, type Page } from 'playwright-core';
import { build, preview } from 'vite';
import { CHROMIUM_ARGS, CHROMIUM_EXECUTABLE } from '../chromium';

/** A served app and a browser on it. */
export interface Session {
  readonly url: string;
  readonly context: BrowserContext;
  readonly page: Page;
  /** Console errors the page printed. */
  readonly errors: string[];
  close(): Promise<void>;
}

/** Starts Vite on a free port and opens the app in a fresh Chromium profile. */
export async function openSession(options: { width?: number; height?: number } = {}): Promise<Session> {
  // the built app: stable while other files change, and what users get
  const outDir = 'dist/e2e-session';
  await build({
    configFile: 'vite.config.ts',
    logLevel: 'error',
    build: { outDir, emptyOutDir: true, sourcemap: false },
  });
  const server = await preview({
    configFile: 'vite.config.ts',
    logLevel: 'error',
    build: { outDir },
    preview: { port: 0, host: '127.0.0.1', strictPort: false },
  });
  const address = server.httpServer?.address();
  const port = typeof address === 'object' && address ? address.port : 5173;
  const url = `http://127.0.0.1:${port}/`;
  const profile = mkdtempSync(join(tmpdir(), 'texgraph-e2e-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM_EXECUTABLE,
    args: [...CHROMIUM_ARGS],
    viewport: { width: options.width ?? 1440, height: options.height ?? 900 },
    deviceScaleFactor: 1,
  });
  await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: url.slice(0, -1) });
  const page = context.pages()[0] ?? (await context.newPage());
  const errors: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(String(e)));
  return {
    url,
    context,
    page,
    errors,
    async close() {
      await context.close();
      await new Promise<void>((resolve) => server.httpServer.close(() => resolve()));
      rmSync(profile, { recursive: true, force: true });
    },
  };
}

/** Waits until the app is up and its previews have nothing left to render. */
export async function waitForIdle(page: Page, timeout = 60_000): Promise<void> {
  await page.waitForFunction(
    () => (window as unknown as { __texgraph?: unknown }).__texgraph !== undefined,
    undefined,
    { timeout },
  );
  await page.evaluate(async () => {
    const tg = (
      window as unknown as {
        __texgraph: {
          app: { previews: { whenIdle(): Promise<void> } | null; main: { whenIdle(): Promise<void> } | null };
        };
      }
    ).__texgraph;
    await new Promise((r) => requestAnimationFrame(() => r(null)));
    await tg.app.previews?.whenIdle();
    await tg.app.main?.whenIdle();
    await new Promise((r) => requestAnimationFrame(() => r(null)));
  });
}
