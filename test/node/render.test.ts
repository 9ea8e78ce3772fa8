import { PassThrough } from 'node:stream';
import { PNG } from 'pngjs';
import { afterAll, describe, expect, it } from 'vitest';
import { render, renderToPng } from '../../src/node/render';
import { closeSharedDevice } from '../../src/node/sharedDevice';
import { uvGraph } from './graphs';

afterAll(() => closeSharedDevice());

describe('render', () => {
  it('draws the slice with u to the right and v up, rows top to bottom', async () => {
    const W = 40;
    const H = 24;
    const img = await render(uvGraph, { width: W, height: H });
    expect(img.data.length).toBe(W * H * 4);
    for (let row = 0; row < H; row++) {
      for (let x = 0; x < W; x++) {
        const i = (row * W + x) * 4;
        expect(Math.abs(img.data[i] - ((x + 0.5) / W) * 255)).toBeLessThanOrEqual(0.51);
        expect(Math.abs(img.data[i + 1] - (1 - (row + 0.5) / H) * 255)).toBeLessThanOrEqual(0.51);
        expect(img.data[i + 3]).toBe(255);
      }
    }
  });

  it('draws solids over the background with the object-space uv on them', async () => {
    const img = await render(uvGraph, { width: 48, height: 48, shape: 'cylinder', background: [0, 0, 1, 1] });
    expect(Array.from(img.data.subarray(0, 4))).toEqual([0, 0, 255, 255]);
    const centre = (24 * 48 + 24) * 4;
    expect(img.data[centre + 2]).toBe(0);
    expect(img.data[centre + 3]).toBe(255);
  });

  it('streams the same pixels into a PNG, also when tiled', async () => {
    const img = await render(uvGraph, { width: 50, height: 30 });
    const out = new PassThrough();
    const parts: Buffer[] = [];
    out.on('data', (b: Buffer) => parts.push(b));
    await renderToPng(uvGraph, out, { width: 50, height: 30, tileSize: 16 });
    const png = PNG.sync.read(Buffer.concat(parts));
    expect([png.width, png.height]).toEqual([50, 30]);
    let worst = 0;
    for (let i = 0; i < img.data.length; i++) worst = Math.max(worst, Math.abs(png.data[i] - img.data[i]));
    expect(worst).toBeLessThanOrEqual(1);
  });

  it('refuses impossible sizes and tileable solids with a message', async () => {
    await expect(render(uvGraph, { width: 0, height: 4 })).rejects.toThrow(/width must be a whole number/);
    await expect(render(uvGraph, { width: 4, height: 4, shape: 'sphere', tileable: true })).rejects.toThrow(
      /--shape slice/,
    );
  });
});

describe('render on solids', () => {
  it("moves the surface along the normal by the graph displacement (the compiler's vertex stage)", async () => {
    const { graph } = await import('./graphs');
    const flat = graph(
      [
        ['uv', 'input/uv'],
        ['out', 'output/surface'],
      ],
      ['uv.out->out.color'],
    );
    const bumped = graph(
      [
        ['uv', 'input/uv'],
        ['d', 'input/float', { value: 0.25 }],
        ['out', 'output/surface'],
      ],
      ['uv.out->out.color', 'd.out->out.displacement'],
    );
    const covered = (img: { data: Uint8Array }) => {
      let n = 0;
      for (let i = 3; i < img.data.length; i += 4) if (img.data[i] === 255) n++;
      return n;
    };
    const a = covered(await render(flat, { width: 64, height: 64, shape: 'sphere' }));
    const b = covered(await render(bumped, { width: 64, height: 64, shape: 'sphere' }));
    // A sphere of radius 1.25 instead of 1 covers about 1.25^2 times the pixels (perspective makes it a little more).
    expect(b / a).toBeGreaterThan(1.4);
    expect(b / a).toBeLessThan(1.8);
  });
});

/** Pixels of an RGBA8 image the solid covers (alpha 255 over a transparent background). */
function coverage(img: { width: number; height: number; data: Uint8Array }): boolean[] {
  return Array.from({ length: img.width * img.height }, (_, i) => img.data[i * 4 + 3] === 255);
}

/** Rows and columns whose covered pixels are not one run: notches or holes in a convex silhouette. */
function brokenRuns(cover: boolean[], width: number, height: number): number {
  let broken = 0;
  const runs = (at: (k: number) => boolean, n: number) => {
    let count = 0;
    for (let k = 0; k < n; k++) if (at(k) && (k === 0 || !at(k - 1))) count++;
    return count;
  };
  for (let y = 0; y < height; y++) if (runs((x) => cover[y * width + x], width) > 1) broken++;
  for (let x = 0; x < width; x++) if (runs((y) => cover[y * width + x], height) > 1) broken++;
  return broken;
}

describe('solids: lit, framed, closed', () => {
  it('lights a white solid like the main preview: 45% ambient up to full where it faces the light', async () => {
    const { graph } = await import('./graphs');
    const white = graph(
      [
        ['c', 'input/color', { color: [1, 1, 1, 1] }],
        ['out', 'output/surface'],
      ],
      ['c.out->out.color'],
    );
    const img = await render(white, { width: 64, height: 64, shape: 'sphere' });
    const values = coverage(img).flatMap((c, i) => (c ? [img.data[i * 4]] : []));
    expect(values.length).toBeGreaterThan(1000);
    // 255 * (0.45 + 0.55 * max(n . l, 0)): never below the ambient, the lit side reaches white.
    expect(Math.min(...values)).toBeGreaterThanOrEqual(Math.floor(0.45 * 255) - 1);
    expect(Math.min(...values)).toBeLessThan(140);
    expect(Math.max(...values)).toBeGreaterThan(248);
    for (let i = 0; i < img.data.length; i += 4) if (img.data[i + 3] === 255) expect(img.data[i + 1]).toBe(img.data[i]);
  });

  it.each(['sphere', 'cube', 'cylinder'] as const)(
    'frames the %s whole by default, displaced by a quarter, in square, wide and tall images',
    async (shape) => {
      const { graph } = await import('./graphs');
      const bumped = graph(
        [
          ['c', 'input/color', { color: [1, 1, 1, 1] }],
          ['d', 'input/float', { value: 0.25 }],
          ['out', 'output/surface'],
        ],
        ['c.out->out.color', 'd.out->out.displacement'],
      );
      for (const [width, height] of [
        [64, 64],
        [96, 48],
        [48, 96],
      ]) {
        const cover = coverage(await render(bumped, { width, height, shape }));
        const border = cover.filter(
          (c, i) => c && (i % width === 0 || i % width === width - 1 || i < width || i >= width * (height - 1)),
        );
        expect(border.length, `${shape} ${width}x${height} touches the border`).toBe(0);
        // Not framed from far away either: the solid spans over half the shorter side.
        const rows = new Set(cover.flatMap((c, i) => (c ? [Math.floor(i / width)] : [])));
        const cols = new Set(cover.flatMap((c, i) => (c ? [i % width] : [])));
        expect(Math.max(rows.size, cols.size)).toBeGreaterThan(Math.min(width, height) / 2);
      }
    },
  );

  it.each(['cube', 'cylinder'] as const)(
    'a displaced %s stays closed: its convex silhouette has no notches or holes along the seams',
    async (shape) => {
      const { graph } = await import('./graphs');
      const bumped = graph(
        [
          ['c', 'input/color', { color: [1, 1, 1, 1] }],
          ['d', 'input/float', { value: 0.25 }],
          ['out', 'output/surface'],
        ],
        ['c.out->out.color', 'd.out->out.displacement'],
      );
      const img = await render(bumped, { width: 160, height: 160, shape });
      expect(brokenRuns(coverage(img), 160, 160)).toBe(0);
    },
  );
});
