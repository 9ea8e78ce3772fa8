import { afterAll, describe, expect, it } from 'vitest';
import { EglDevice } from '../../src/node/EglDevice';
import { renderStrips, type StripJob } from '../../src/node/renderStrips';
import { viewVertexShader, type SurfaceView } from '../../src/render/surfaceView';

const FRAG = `#version 300 es
precision highp float;
in vec3 tg_position;
in vec3 tg_normal;
in vec2 tg_uv;
uniform float tg_time;
uniform float u_freq;
out vec4 tg_fragColor;
void main() {
  vec3 p = tg_position * u_freq + tg_time;
  tg_fragColor = vec4(0.5 + 0.5 * sin(p.x * 1.7 + cos(p.y * 2.3)), 0.5 + 0.5 * cos(p.y * 3.1 - p.z), fract(p.x * p.y), 1.0);
}
`;

const device = new EglDevice();
afterAll(() => device.dispose());

/** Renders into one top-down RGBA8 buffer. */
async function render(
  view: SurfaceView,
  width: number,
  height: number,
  extra: Partial<StripJob> = {},
  tileSize?: number,
  maxStripBytes?: number,
) {
  const result = device.createProgram(viewVertexShader(view), FRAG);
  if (!result.ok) throw new Error(result.error.log);
  const out = new Uint8Array(width * height * 4);
  const strips: number[] = [];
  await renderStrips(
    device,
    { program: result.program, uniforms: { u_freq: { type: 'float', value: 6 } }, view, width, height, ...extra },
    (strip, top, rows) => {
      strips.push(rows);
      for (let r = 0; r < rows; r++)
        out.set(strip.subarray((rows - 1 - r) * width * 4, (rows - r) * width * 4), (top + r) * width * 4);
    },
    { tileSize, maxStripBytes },
  );
  device.deleteProgram(result.program);
  return { out, strips };
}

function maxDiff(a: Uint8Array, b: Uint8Array): number {
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
}

describe('renderStrips', () => {
  it('gives the same slice pixels tiled and in one piece, top strip first', async () => {
    const whole = await render({ shape: 'slice' }, 100, 70);
    const tiled = await render({ shape: 'slice' }, 100, 70, {}, 32, 100 * 4 * 20);
    expect(whole.strips).toEqual([70]);
    expect(tiled.strips).toEqual([20, 20, 20, 10]);
    expect(maxDiff(whole.out, tiled.out)).toBeLessThanOrEqual(1);
    // Image row 0 is the top: texture y = 1 - 0.5/70 there.
    const y = 1 - 0.5 / 70;
    const g = 0.5 + 0.5 * Math.cos(y * 6 * 3.1);
    expect(Math.abs(whole.out[1] - g * 255)).toBeLessThanOrEqual(1.5);
  });

  it('gives the same sphere pixels tiled and in one piece, with a transparent background', async () => {
    const view: SurfaceView = { shape: 'sphere', time: 0.25 };
    const whole = await render(view, 64, 64);
    const tiled = await render(view, 64, 64, {}, 24);
    let differing = 0;
    for (let i = 0; i < whole.out.length; i += 4)
      if (maxDiff(whole.out.subarray(i, i + 4), tiled.out.subarray(i, i + 4)) > 2) differing++;
    // Clip-space tiling may move an edge sample by a rounding step, never more.
    expect(differing).toBeLessThanOrEqual(4);
    expect(whole.out[(32 * 64 + 32) * 4 + 3]).toBe(255);
    expect(Array.from(whole.out.subarray(0, 4))).toEqual([0, 0, 0, 0]);
  });

  it('makes a seamless tile with --tileable and keeps the unblended quarter as rendered', async () => {
    const W = 64;
    const plain = await render({ shape: 'slice' }, W, W);
    const tile = await render({ shape: 'slice' }, W, W, { tileable: true }, 16);
    const at = (img: Uint8Array, x: number, y: number, c: number) => img[(((y + W) % W) * W + ((x + W) % W)) * 4 + c];
    // The bottom-left quarter of the image (u, v < 0.5: image rows W/2.., columns ..W/2) lies outside both blend bands.
    for (let y = W / 2; y < W; y++)
      for (let x = 0; x < W / 2; x++)
        for (let c = 0; c < 4; c++)
          expect(Math.abs(at(tile.out, x, y, c) - at(plain.out, x, y, c))).toBeLessThanOrEqual(1);
    // Across the wrap, neighbours differ no more than neighbours inside the image do.
    let seam = 0;
    let inner = 0;
    for (let i = 0; i < W; i++) {
      for (let c = 0; c < 2; c++) {
        seam = Math.max(
          seam,
          Math.abs(at(tile.out, W - 1, i, c) - at(tile.out, 0, i, c)),
          Math.abs(at(tile.out, i, W - 1, c) - at(tile.out, i, 0, c)),
        );
        inner = Math.max(
          inner,
          Math.abs(at(tile.out, W / 2, i, c) - at(tile.out, W / 2 - 1, i, c)),
          Math.abs(at(tile.out, i, W / 2, c) - at(tile.out, i, W / 2 - 1, c)),
        );
      }
    }
    expect(seam).toBeLessThanOrEqual(inner + 2);
    // Without blending the same seam is a visible jump.
    let plainSeam = 0;
    for (let i = 0; i < W; i++)
      plainSeam = Math.max(plainSeam, Math.abs(at(plain.out, W - 1, i, 0) - at(plain.out, 0, i, 0)));
    expect(plainSeam).toBeGreaterThan(inner + 20);
    await expect(render({ shape: 'sphere' }, 8, 8, { tileable: true })).rejects.toThrow(/--shape slice/);
  });
});
