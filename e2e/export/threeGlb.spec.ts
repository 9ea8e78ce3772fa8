/**
 * The exported set in three.js: `texgraph export` (Mesa, headless) writes the gltf preset
 * with its GLB and the unreal preset; in Chromium three.js's GLTFLoader loads the GLB and
 * renders the plane with an orthographic camera fitted to it. Unlit, its base colour must
 * equal texgraph's own 2D base-colour view (WebGL2) within 4/255 on 99.5% of pixels, so
 * orientation, the UV flip and sRGB handling are right. Lit from one side and then the
 * other, the change in brightness must follow the bump as texgraph's shading does, for the
 * GLB's OpenGL normal map and for the unreal preset's DirectX one read with normalScale.y = -1.
 */
import { expect, test, type Page } from '@playwright/test';
import { execFileSync } from 'node:child_process';
import { mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import type { GraphDocument } from '../../src/graph/types';

const SIZE = 256;
const DIR = join('test-results', 'e2e-three-glb');

/** Perlin noise scaled 6x: through a ramp as the colour, as the height (a strong bump) and the roughness. */
const doc: GraphDocument = {
  format: 'texgraph/1',
  nodes: [
    { id: 'pos', type: 'input/position', position: [0, 0], params: {} },
    { id: 'scale', type: 'coord/scale', position: [200, 0], params: { uniform_factor: 6 } },
    { id: 'noise', type: 'noise/perlin3', position: [400, 0], params: {} },
    { id: 'ramp', type: 'color/ramp', position: [600, 0], params: {} },
    { id: 'out', type: 'output/surface', position: [800, 0], params: { metallic: 0, bump_strength: 0.4 } },
  ],
  edges: [
    { id: 'e1', from: { node: 'pos', port: 'out' }, to: { node: 'scale', port: 'p' } },
    { id: 'e2', from: { node: 'scale', port: 'out' }, to: { node: 'noise', port: 'p' } },
    { id: 'e3', from: { node: 'noise', port: 'out' }, to: { node: 'ramp', port: 't' } },
    { id: 'e4', from: { node: 'ramp', port: 'out' }, to: { node: 'out', port: 'color' } },
    { id: 'e5', from: { node: 'noise', port: 'out' }, to: { node: 'out', port: 'height' } },
  ],
  groups: {},
};

let glb = '';
let directXNormal = '';

test.beforeAll(() => {
  rmSync(DIR, { recursive: true, force: true });
  mkdirSync(DIR, { recursive: true });
  const graph = join(DIR, 'bump.json');
  writeFileSync(graph, JSON.stringify(doc));
  const cli = (preset: string, ...extra: string[]) =>
    execFileSync(
      'npx',
      [
        'tsx',
        'src/cli/texgraph.ts',
        'export',
        graph,
        '-o',
        join(DIR, preset),
        '--preset',
        preset,
        '--size',
        `${SIZE}`,
        ...extra,
      ],
      { stdio: 'pipe' },
    );
  cli('gltf', '--glb');
  cli('unreal');
  glb = readFileSync(join(DIR, 'gltf', 'bump.glb')).toString('base64');
  directXNormal = readFileSync(join(DIR, 'unreal', 'T_Bump_N.png')).toString('base64');
});

async function open(page: Page): Promise<void> {
  page.on('pageerror', (error) => console.error(`[page error] ${error.message}`));
  await page.goto('/e2e/export/three-harness.html');
  await page.waitForLoadState('networkidle');
  await page.waitForFunction(() => typeof window.threeHarness === 'object');
}

/** Rec. 709 luma of each pixel. */
function luma(pixels: readonly number[]): Float64Array {
  const out = new Float64Array(pixels.length / 4);
  for (let i = 0; i < out.length; i++)
    out[i] = 0.2126 * pixels[i * 4] + 0.7152 * pixels[i * 4 + 1] + 0.0722 * pixels[i * 4 + 2];
  return out;
}

/** Pearson correlation of two images' brightness changes. */
function correlation(a: Float64Array, b: Float64Array): number {
  const mean = (v: Float64Array) => v.reduce((s, x) => s + x, 0) / v.length;
  const ma = mean(a);
  const mb = mean(b);
  let ab = 0;
  let aa = 0;
  let bb = 0;
  for (let i = 0; i < a.length; i++) {
    ab += (a[i] - ma) * (b[i] - mb);
    aa += (a[i] - ma) ** 2;
    bb += (b[i] - mb) ** 2;
  }
  return ab / Math.sqrt(aa * bb);
}

test('three.js GLTFLoader shows the exported base colour as texgraph 2D view does, within 4/255 on 99.5% of pixels', async ({
  page,
}) => {
  await open(page);
  const three = await page.evaluate(([g, s]) => window.threeHarness.three(g, s, { mode: 'unlit' }), [
    glb,
    SIZE,
  ] as const);
  const own = await page.evaluate(([d, s]) => window.threeHarness.texgraph(d, s, 'baseColor'), [doc, SIZE] as const);
  await page.screenshot({ path: join(DIR, 'unlit.png') });
  // GLTFLoader tags the base colour sRGB and the data maps linear, as the glTF spec says.
  expect(three.info).toMatchObject({ baseColorSpace: 'srgb', normalColorSpace: '', ormColorSpace: '', tangents: true });
  let off = 0;
  let worst = 0;
  for (let p = 0; p < SIZE * SIZE; p++) {
    let d = 0;
    for (let c = 0; c < 3; c++) d = Math.max(d, Math.abs(three.pixels[p * 4 + c] - own[p * 4 + c]));
    worst = Math.max(worst, d);
    if (d > 4) off++;
  }
  console.log(`base colour: ${off} of ${SIZE * SIZE} pixels beyond 4/255, worst ${worst}`);
  expect(off / (SIZE * SIZE)).toBeLessThanOrEqual(0.005);
  // Not a flat image: a flip or a mirror of the noise could not pass.
  const l = luma(own);
  expect(Math.max(...l) - Math.min(...l)).toBeGreaterThan(60);
});

/** Brightness lit from `light` minus lit from its mirror image across the normal, in three.js and in texgraph. */
async function relief(
  page: Page,
  light: readonly [number, number, number],
  view: { normalMap?: string; normalScaleY?: number },
) {
  const mirror: [number, number, number] = [-light[0], -light[1], light[2]];
  const three = async (l: readonly [number, number, number]) =>
    luma(
      (
        await page.evaluate(([g, s, v]) => window.threeHarness.three(g, s, v), [
          glb,
          SIZE,
          { mode: 'lit', light: l, ...view },
        ] as const)
      ).pixels,
    );
  const own = async (l: readonly [number, number, number]) =>
    luma(await page.evaluate(([d, s, v]) => window.threeHarness.texgraph(d, s, 'shaded', v), [doc, SIZE, l] as const));
  const [t1, t2, o1, o2] = [await three(light), await three(mirror), await own(light), await own(mirror)];
  return { three: t1.map((v, i) => v - t2[i]), texgraph: o1.map((v, i) => v - o2[i]) };
}

for (const preset of ['gltf', 'unreal'] as const) {
  test(`lit from the right and from above, the ${preset} normal map brightens the same slopes in three.js as in texgraph`, async ({
    page,
  }) => {
    await open(page);
    const view = preset === 'unreal' ? { normalMap: directXNormal, normalScaleY: -1 } : {};
    for (const light of [
      [1, 0, 0.6],
      [0, 1, 0.6],
    ] as const) {
      const { three, texgraph } = await relief(page, light, view);
      const r = correlation(three, texgraph);
      console.log(`${preset}, light ${light}: correlation ${r.toFixed(3)}`);
      // The same bump lit the same way: strongly alike; a flipped axis would make it negative.
      expect(r).toBeGreaterThan(0.8);
    }
    await page.screenshot({ path: join(DIR, `lit-${preset}.png`) });
  });
}
