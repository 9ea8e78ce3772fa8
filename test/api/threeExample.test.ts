/**
 * examples/three runs: served by its own Vite config, in Chromium, it draws frames
 * without errors, the fire texture (texgraph's WebGLTexture as a three.js map) and the
 * marble solid (texgraph's GLSL function in a ShaderMaterial) both show, and the
 * strength slider changes the marble through setParameter. The scene is held at a fixed
 * time (?time=), and each check waits for the frame drawn with the state it set, so the
 * pictures do not depend on the machine's speed.
 */
import { existsSync, writeFileSync, mkdirSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { fileURLToPath } from 'node:url';
import { PNG } from 'pngjs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openBrowser, type BrowserSession } from './browser';

const EXAMPLE = fileURLToPath(new URL('../../examples/three/', import.meta.url));
// three is the example's own dev dependency, installed by scripts/ensure.mjs (npm test).
const installed = existsSync(`${EXAMPLE}node_modules/three/package.json`);
/** The scene's time: a fire frame with flames over most of the knot. */
const TIME = 1;
let session: BrowserSession;

interface Region {
  readonly coloured: number;
  readonly mean: readonly number[];
}

/** Pixels of a screenshot region that are not the scene background, and their mean colour. */
function region(png: PNG, x0: number, x1: number): Region {
  let coloured = 0;
  const sum = [0, 0, 0];
  for (let y = 0; y < png.height; y++) {
    for (let x = x0; x < x1; x++) {
      const i = (y * png.width + x) * 4;
      const [r, g, b] = [png.data[i], png.data[i + 1], png.data[i + 2]];
      if (Math.abs(r - 0x15) + Math.abs(g - 0x17) + Math.abs(b - 0x1c) < 24) continue;
      coloured++;
      sum[0] += r;
      sum[1] += g;
      sum[2] += b;
    }
  }
  return { coloured, mean: sum.map((s) => s / Math.max(1, coloured)) };
}

/** Pixels of columns x0..x1 coloured like flames: bright, red over green by half, red over twice the blue. */
function flamePixels(png: PNG, x0: number, x1: number): number {
  let n = 0;
  for (let y = 0; y < png.height; y++) {
    for (let x = x0; x < x1; x++) {
      const i = (y * png.width + x) * 4;
      const [r, g, b] = [png.data[i], png.data[i + 1], png.data[i + 2]];
      if (r > 80 && r > 2 * b && r > 1.5 * g) n++;
    }
  }
  return n;
}

/** What the example's last drawn frame showed (main.js sets it after each render). */
interface Drawn {
  readonly frames: number;
  readonly time: number;
  readonly strength: number;
}

/** Waits until a frame drawn after the last one seen now shows `strength` at the fixed time. */
async function frameWith(page: Page, strength: number): Promise<void> {
  const seen = await page.evaluate(() => (window as unknown as { texgraphDrawn?: Drawn }).texgraphDrawn?.frames ?? 0);
  await page.waitForFunction(
    ([after, t, s]) => {
      const d = (window as unknown as { texgraphDrawn?: Drawn }).texgraphDrawn;
      return d !== undefined && d.frames > after && d.time === t && d.strength === s;
    },
    [seen, TIME, strength] as const,
    { timeout: 90_000 },
  );
}

/** Pixels of columns x0..x1 whose colour differs between two screenshots by more than 24 (sum over r, g, b). */
function changedPixels(a: PNG, b: PNG, x0: number, x1: number): number {
  let changed = 0;
  for (let y = 0; y < a.height; y++) {
    for (let x = x0; x < x1; x++) {
      const i = (y * a.width + x) * 4;
      if (Math.abs(a.data[i] - b.data[i]) + Math.abs(a.data[i + 1] - b.data[i + 1]) + Math.abs(a.data[i + 2] - b.data[i + 2]) > 24) changed++;
    }
  }
  return changed;
}

describe('examples/three', () => {
  beforeAll(async () => {
    if (!installed) throw new Error('examples/three/node_modules is missing: npm test installs it (scripts/ensure.mjs), or run npm install --prefix examples/three');
    // Small: SwiftShader draws every pixel on the CPU.
    session = await openBrowser(EXAMPLE, { configFile: `${EXAMPLE}vite.config.js`, viewport: { width: 400, height: 240 } });
    await session.page.goto(`${session.url}?size=128&time=${TIME}`);
    await session.page.addStyleTag({ content: '.panel { opacity: 0 }' });
  }, 120_000);
  afterAll(async () => session?.close());

  it('shows the fire texture and the marble solid, and the slider changes the marble', { timeout: 90_000 }, async () => {
    const page = session.page;
    expect(await page.locator('#play').isChecked()).toBe(false);
    await frameWith(page, 0.5);
    // The meshes sit left and right of the middle (the panel is transparent).
    const shot = async () => PNG.sync.read(await page.screenshot());
    const before = await shot();
    mkdirSync('test-results/api', { recursive: true });
    writeFileSync('test-results/api/three-example.png', PNG.sync.write(before));
    const fire = region(before, 0, 200);
    const marble = region(before, 200, 400);
    expect(fire.coloured).toBeGreaterThan(3000);
    expect(marble.coloured).toBeGreaterThan(3000);
    // Fire shows red-orange flames on the knot (by hue: lit and shadowed sides differ in
    // brightness, not in the ratio of red to blue; the flames' black sky is most of it);
    // marble is pale.
    expect(flamePixels(before, 0, 200)).toBeGreaterThan(600);
    expect(marble.mean[2]).toBeGreaterThan(100);
    await page.locator('#strength').fill('2');
    await frameWith(page, 2);
    const after = await shot();
    // The veins move (their mean colour hardly does); the fire, drawn at the same time, stays.
    expect(changedPixels(before, after, 200, 400)).toBeGreaterThan(1000);
    expect(changedPixels(before, after, 0, 200)).toBe(0);
    expect(session.errors).toEqual([]);
  });
});
