/** Opens the render harness page and waits until it is ready (and Vite has finished any first-run reload). */
import type { Page } from '@playwright/test';

export async function openHarness(page: Page): Promise<void> {
  // Exceptions inside animation frames never reach page.evaluate: surface them in the test log.
  page.on('pageerror', (error) => console.error(`[page error] ${error.message}`));
  page.on('crash', () => console.error('[page crashed]'));
  page.on('framenavigated', (frame) => {
    if (frame === page.mainFrame()) console.error(`[page navigated] ${frame.url()}`);
  });
  page.on('console', (message) => {
    if (message.type() === 'error' || message.type() === 'warning')
      console.error(`[page ${message.type()}] ${message.text()}`);
  });
  await page.goto('/e2e/render/preview-harness.html');
  // On a cold dependency cache Vite may optimise a dependency late and reload the page once.
  await page.waitForLoadState('networkidle');
  await page.waitForFunction(() => typeof window.harness === 'object');
}
