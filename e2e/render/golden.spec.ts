/**
 * Golden images in Chromium (docs/architecture.md, "Golden images"): every example graph and every
 * library node rendered through WebGL2 on SwiftShader, compared on raw read-back pixels with
 * test/golden/<case>.chromium-swiftshader.png (2/255, 0.1%), and with the Mesa golden of
 * the same case (cross-renderer: 4/255, 0.5%). Failures leave actual, expected and diff
 * PNGs in test-results/golden/. GOLDEN_UPDATE=1 writes only failing or missing Chromium goldens.
 *
 * On solids the two rasterisers disagree at the silhouette (which pixel centres a
 * triangle covers) and where fwidth-filtered detail meets grazing angles (derivatives
 * are approximated per pixel quad differently); about 1-3% of a sphere's pixels. Solids
 * are therefore held to 4/255 on at most 5% of pixels: the same picture, not the same edges.
 */
import { mkdir, readFile, rename, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { expect, test, type Page } from '@playwright/test';
import { PNG } from 'pngjs';
import { comparePixels } from '../../src/node/comparePixels';
import { graphCases, libraryCases, type GoldenCase } from '../../src/node/goldenCases';
import { encodePng } from '../../src/node/PngWriter';
import { openHarness } from './openHarness';
import type { CaseImage } from './renderCase';

const DIR = 'test/golden';
const RESULTS = join('test-results', 'golden');
const RENDERER = 'chromium-swiftshader';
const MESA = 'mesa-llvmpipe';
const UPDATE = process.env.GOLDEN_UPDATE === '1';
const CROSS = { channelTolerance: 4, maxFailFraction: 0.005 };
const CROSS_SOLID = { channelTolerance: 4, maxFailFraction: 0.05 };

async function readPng(path: string): Promise<PNG | null> {
  try {
    return PNG.sync.read(await readFile(path));
  } catch (e) {
    if ((e as NodeJS.ErrnoException).code === 'ENOENT') return null;
    throw e;
  }
}

async function writeFailure(
  name: string,
  suffix: string,
  actual: Uint8Array,
  expected: Uint8Array | null,
  diff: Uint8Array | null,
  w: number,
  h: number,
) {
  await mkdir(RESULTS, { recursive: true });
  await writeFile(join(RESULTS, `${name}.${suffix}.actual.png`), encodePng(w, h, actual));
  if (expected) await writeFile(join(RESULTS, `${name}.${suffix}.expected.png`), encodePng(w, h, expected));
  if (diff) await writeFile(join(RESULTS, `${name}.${suffix}.diff.png`), encodePng(w, h, diff));
}

test.describe.configure({ mode: 'serial' });

let cases: GoldenCase[] = [];
const rendered = new Map<string, CaseImage>();

test.beforeAll(async ({ browser }) => {
  test.setTimeout(600_000);
  cases = [...(await graphCases('public/examples', 'example-')), ...libraryCases()];
  const page: Page = await browser.newPage();
  await openHarness(page);
  const jobs = cases
    .filter((c) => c.doc)
    .map((c) => ({ name: c.name, doc: c.doc!, options: { ...c.options, onProgress: undefined } }));
  // Batches keep each evaluate short (and its reply small).
  for (let i = 0; i < jobs.length; i += 8) {
    const out = await page.evaluate((batch) => window.harness.renderCases(batch), jobs.slice(i, i + 8));
    for (const r of out) rendered.set(r.name, r.image);
  }
  await page.close();
});

test('covers every case the Mesa goldens cover', async () => {
  expect(cases.length).toBeGreaterThan(50);
  expect(rendered.size).toBe(cases.filter((c) => c.doc).length);
});

test('matches the Chromium goldens, and the Mesa goldens within cross-renderer tolerance', async () => {
  const problems: string[] = [];
  const cross: string[] = [];
  const solidNotes: string[] = [];
  for (const c of cases) {
    const image = rendered.get(c.name);
    if (!image || !image.ok) {
      problems.push(`${c.name}: does not render: ${image && !image.ok ? image.message : 'unreadable case'}`);
      continue;
    }
    const { width, height } = image;
    const actual = new Uint8Array(Buffer.from(image.base64, 'base64'));
    const path = join(DIR, `${c.name}.${RENDERER}.png`);
    const golden = await readPng(path);
    const same =
      golden && golden.width === width && golden.height === height
        ? comparePixels(actual, new Uint8Array(golden.data), width, height)
        : null;
    if (!same || !same.pass) {
      if (UPDATE) {
        await writeFile(`${path}.tmp`, encodePng(width, height, actual));
        await rename(`${path}.tmp`, path);
      } else {
        await writeFailure(
          c.name,
          RENDERER,
          actual,
          golden ? new Uint8Array(golden.data) : null,
          same?.diff ?? null,
          width,
          height,
        );
        problems.push(
          golden
            ? `${path}: ${same ? `${same.failedPixels}/${same.totalPixels} pixels differ (max ${same.maxChannelDiff}/255)` : 'size differs'}; images in ${RESULTS}`
            : `${path} is missing (actual in ${RESULTS}); GOLDEN_UPDATE=1 writes it`,
        );
      }
    }
    const mesa = await readPng(join(DIR, `${c.name}.${MESA}.png`));
    if (mesa && mesa.width === width && mesa.height === height) {
      const solid = (c.options.shape ?? 'slice') !== 'slice';
      const vs = comparePixels(actual, new Uint8Array(mesa.data), width, height, solid ? CROSS_SOLID : CROSS);
      if (solid && vs.failedPixels > vs.totalPixels * CROSS.maxFailFraction)
        solidNotes.push(`${c.name} ${((100 * vs.failedPixels) / vs.totalPixels).toFixed(1)}%`);
      if (!vs.pass) {
        await writeFailure(c.name, `${RENDERER}-vs-${MESA}`, actual, new Uint8Array(mesa.data), vs.diff, width, height);
        cross.push(
          `${c.name}: ${vs.failedPixels}/${vs.totalPixels} pixels beyond 4/255 of Mesa (max ${vs.maxChannelDiff}/255)`,
        );
      }
    }
  }
  console.log(
    `[golden] ${cases.length} cases; ${problems.length} Chromium golden problems; ${cross.length} beyond cross-renderer tolerance${cross.length ? `:\n  ${cross.join('\n  ')}` : ''}; solids past the flat-image 0.5%: ${solidNotes.join(', ') || 'none'}`,
  );
  expect(problems, problems.join('\n')).toEqual([]);
  expect(cross, cross.join('\n')).toEqual([]);
});
