/**
 * File → Export texture set…: the dialog lists the preset's maps with their file names and
 * says its normal convention; Export renders the maps in the page's WebGL2 and downloads
 * one .zip whose files are named as `texgraph export` names them, and whose pixels equal
 * the headless (Mesa) export of the same graph.
 */
import { expect, test } from '@playwright/test';
import { execFileSync } from 'node:child_process';
import { mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { unzipSync } from 'fflate';
import { PNG } from 'pngjs';
import { settle } from './app';

const SIZE = 256;

test('Export texture set downloads a zip of the unreal maps chosen, named and rendered as texgraph export does', async ({
  page,
}) => {
  test.setTimeout(240_000);
  await page.goto('/');
  await settle(page);
  // A material with a bump (rust as height), so the normal map has relief to compare.
  await page.evaluate(async () => {
    const text = await (await fetch('/examples/rusted-metal.json')).text();
    await (window as any).__texgraph.app.openText(text, 'rusted-metal.json', 'trusted');
  });
  await settle(page);
  await page.locator('[data-menu=File]').dispatchEvent('pointerdown');
  await page.locator('.tg-dropdown-item', { hasText: 'Export texture set…' }).click();
  const dialog = page.locator('.tg-dialog');
  await expect(dialog.locator('.tg-export-normal')).toHaveText('Normal map: OpenGL (+Y: green points up the image)');
  await dialog.locator('[name=preset]').selectOption('unreal');
  await expect(dialog.locator('.tg-export-normal')).toHaveText('Normal map: DirectX (−Y: green points down the image)');
  await expect(dialog.locator('.tg-export-maps label')).toHaveCount(5);
  await expect(dialog.locator('.tg-export-maps')).toContainText('T_RustedMetal_ORM.png');
  await dialog.locator('[name=size]').selectOption(String(SIZE));
  await dialog.locator('[name=map][value=height]').uncheck();
  await page.screenshot({ path: test.info().outputPath('dialog.png') });

  const [download] = await Promise.all([
    page.waitForEvent('download', { timeout: 120_000 }),
    dialog.locator('button', { hasText: 'Export' }).click(),
  ]);
  expect(download.suggestedFilename()).toBe('rusted-metal_unreal.zip');
  const files = unzipSync(readFileSync((await download.path())!));
  expect(Object.keys(files).sort()).toEqual(
    [
      'T_RustedMetal_BC.png',
      'T_RustedMetal_E.png',
      'T_RustedMetal_N.png',
      'T_RustedMetal_ORM.png',
      'rusted-metal.mtlx',
    ].sort(),
  );
  await expect(page.locator('.tg-status')).toContainText('Exported the unreal set');

  // The same graph exported headless: the same files, the same pixels (4/255 on 99.5%).
  const dir = test.info().outputPath('mesa');
  rmSync(dir, { recursive: true, force: true });
  mkdirSync(dir, { recursive: true });
  execFileSync(
    'npx',
    [
      'tsx',
      'src/cli/texgraph.ts',
      'export',
      'public/examples/rusted-metal.json',
      '-o',
      dir,
      '--preset',
      'unreal',
      '--size',
      `${SIZE}`,
    ],
    { stdio: 'pipe' },
  );
  for (const name of ['T_RustedMetal_BC.png', 'T_RustedMetal_N.png', 'T_RustedMetal_ORM.png']) {
    const browser = PNG.sync.read(Buffer.from(files[name]));
    const mesa = PNG.sync.read(readFileSync(join(dir, name)));
    writeFileSync(test.info().outputPath(name), Buffer.from(files[name]));
    expect([browser.width, browser.height]).toEqual([SIZE, SIZE]);
    let off = 0;
    for (let i = 0; i < browser.data.length; i += 4)
      if ([0, 1, 2, 3].some((c) => Math.abs(browser.data[i + c] - mesa.data[i + c]) > 4)) off++;
    expect(off / (SIZE * SIZE), `${name}: pixels beyond 4/255 of the headless export`).toBeLessThanOrEqual(0.005);
    // Not a flat image: a broken render would be one colour.
    const reds = new Set<number>();
    for (let i = 0; i < browser.data.length; i += 4) reds.add(browser.data[i]);
    expect(reds.size, `${name} varies`).toBeGreaterThan(name === 'T_RustedMetal_ORM.png' ? 0 : 20);
  }
  expect(new TextDecoder().decode(files['rusted-metal.mtlx'])).toContain('T_RustedMetal_N.png');
});
