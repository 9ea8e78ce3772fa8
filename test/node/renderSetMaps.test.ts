/**
 * A texture set in one draw (src/export/renderSet.ts) on Mesa: every map equals that map
 * rendered alone by its own program (mapMain, the shader's exact bump), tiled or not,
 * tileable or not; the slice's normals from neighbouring texels match analytic normals.
 */
import { afterAll, describe, expect, it } from 'vitest';
import {
  encodeMap,
  MAPS,
  mapSpec,
  renderSetMaps,
  sliceGeometry,
  type MapId,
  type SetGeometry,
} from '../../src/export/index';
import type { SurfaceView } from '../../src/render/surfaceView';
import { renderMap, renderMaps } from '../../src/node/exportSet';
import { heightReadsUv } from '../../src/compiler/material';
import { materialProgram } from '../../src/node/renderMaterial';
import { closeSharedDevice, sharedDevice } from '../../src/node/sharedDevice';
import { graph } from './graphs';

afterAll(() => closeSharedDevice());

const VIEW: SurfaceView = { shape: 'slice', time: 0 };
const SIZE = 64;
const IDS = Object.keys(MAPS) as MapId[];

/** Every material input in use: a noise in colour and roughness, a smooth bump, a tilted normal input, constants. */
const rich = graph(
  [
    ['pos', 'input/position'],
    ['scale', 'coord/scale', { uniform_factor: 3 }],
    ['noise', 'noise/perlin3'],
    ['ramp', 'color/ramp'],
    ['h', 'code', {}, { code: 'float f(vec3 p) { return 0.01 * sin(11.0 * p.x) * cos(7.0 * p.y); }' }],
    [
      'out',
      'output/surface',
      {
        metallic: 0.3,
        occlusion: 0.8,
        opacity: 0.6,
        emission: [0.1, 0.5, 0.2],
        normal: [0.1, -0.2, 0.97],
        bump_strength: 1.5,
      },
    ],
  ],
  [
    'pos.out->scale.p',
    'scale.out->noise.p',
    'noise.out->ramp.t',
    'ramp.out->out.color',
    'noise.out->out.roughness',
    'pos.out->h.p',
    'h.out->out.height',
  ],
);

/** The samples of every map from one draw per tile, on `geometry` (the slice unless given). */
function oneDraw(doc: typeof rich, tileable: boolean, geometry?: SetGeometry) {
  return renderSetMaps(
    sharedDevice(),
    (channels, main, bumpByCaller) => materialProgram(doc, VIEW, channels, main, bumpByCaller),
    geometry ?? sliceGeometry(VIEW, SIZE, SIZE, tileable),
    IDS.map(mapSpec),
    SIZE,
    { tile: 24 }, // tiles of 24, 24 and 16: tile edges inside the image
  );
}

type V = [number, number, number];
const decoded = (s: ArrayLike<number>, i: number, flipY = false): V => {
  const v: V = [s[i * 3] / 127.5 - 1, s[i * 3 + 1] / 127.5 - 1, s[i * 3 + 2] / 127.5 - 1];
  if (flipY) v[1] = -v[1];
  const l = Math.hypot(...v);
  return [v[0] / l, v[1] / l, v[2] / l];
};
const angle = (a: V, b: V) =>
  (Math.acos(Math.min(1, Math.max(-1, a[0] * b[0] + a[1] * b[1] + a[2] * b[2]))) * 180) / Math.PI;

/** The largest sample difference between two maps, and for normal maps the largest angle between their vectors. */
function compare(id: MapId, got: Uint8Array | Uint16Array, alone: Uint8Array | Uint16Array) {
  expect(got.length, id).toBe(alone.length);
  let diff = 0;
  for (let i = 0; i < got.length; i++) diff = Math.max(diff, Math.abs(got[i] - alone[i]));
  let worst = 0;
  if (mapSpec(id).normal)
    for (let p = 0; p < SIZE * SIZE; p++) worst = Math.max(worst, angle(decoded(got, p), decoded(alone, p)));
  return { diff, worst };
}

describe('a texture set in one draw', () => {
  for (const tileable of [false, true]) {
    it(`gives every map as its own render does${tileable ? ', tileable' : ''}: samples within 1 (8-bit) or 2 (16-bit), normals within 1 degree of the shader's exact bump`, async () => {
      const maps = await oneDraw(rich, tileable);
      expect([...maps.keys()].sort()).toEqual([...IDS].sort());
      let tilt = 0;
      for (const id of IDS) {
        const spec = mapSpec(id);
        const alone = encodeMap(spec, renderMap(rich, id, SIZE, tileable), SIZE, SIZE);
        const { diff, worst } = compare(id, maps.get(id)!, alone);
        // 8-bit values: the render target rounds them (a float render rounded on the CPU differs at exact halves).
        expect(diff, id).toBeLessThanOrEqual(spec.bitDepth === 16 ? 2 : 1);
        if (spec.normal) {
          expect(worst, id).toBeLessThan(1);
          const n = maps.get(id)!;
          for (let p = 0; p < SIZE * SIZE; p++) tilt = Math.max(tilt, angle(decoded(n, p), [0, 0, 1]));
        }
      }
      expect(tilt).toBeGreaterThan(10); // the bump and the normal input really tilt the normals
    });
  }

  it('takes the shader exact normals on a geometry without texel neighbours (a bake), equal to the normal map alone', async () => {
    const { texel: _, ...noTexels } = sliceGeometry(VIEW, SIZE, SIZE, false);
    const maps = await oneDraw(rich, false, noTexels);
    for (const id of ['normalOpenGL', 'normalDirectX', 'baseColor', 'height'] as const) {
      const alone = encodeMap(mapSpec(id), renderMap(rich, id, SIZE), SIZE, SIZE);
      expect(compare(id, maps.get(id)!, alone).diff, id).toBeLessThanOrEqual(1);
    }
  });

  it('keeps the exact bump for a height that reads uv: its normal map is as flat as the preview shades it', async () => {
    const uvHeight = graph(
      [
        ['uv', 'input/uv'],
        ['out', 'output/surface', { bump_strength: 1 }],
      ],
      ['uv.u->out.height'],
    );
    expect(heightReadsUv(uvHeight)).toBe(true);
    expect(heightReadsUv(rich)).toBe(false);
    const maps = await renderMaps(uvHeight, [mapSpec('normalOpenGL'), mapSpec('height')], SIZE);
    const normal = maps.get('normalOpenGL')!;
    for (let p = 0; p < SIZE * SIZE; p++) expect(angle(decoded(normal, p), [0, 0, 1])).toBeLessThan(0.5);
    // The height itself is the ramp of u.
    const height = maps.get('height')!;
    expect(height[SIZE - 1] - height[0]).toBeGreaterThan(60000);
  });

  it("turns a sine height into the analytic normal within 1 degree on every pixel, the image's edges included", async () => {
    const A = 0.05;
    const k = 20;
    const s = 1;
    const doc = graph(
      [
        ['pos', 'input/position'],
        ['h', 'code', {}, { code: `float f(vec3 p) { return ${A} * sin(${k}.0 * p.x) * cos(${k}.0 * p.y); }` }],
        ['out', 'output/surface', { bump_strength: s }],
      ],
      ['pos.out->h.p', 'h.out->out.height'],
    );
    const N = 128;
    const maps = await renderSetMaps(
      sharedDevice(),
      (channels, main, bumpByCaller) => materialProgram(doc, VIEW, channels, main, bumpByCaller),
      sliceGeometry(VIEW, N, N, false),
      [mapSpec('normalOpenGL'), mapSpec('normalDirectX')],
      N,
      { tile: 50 },
    );
    let worst = 0;
    let tilt = 0;
    for (const [id, flipY] of [
      ['normalOpenGL', false],
      ['normalDirectX', true],
    ] as const) {
      const n = maps.get(id)!;
      for (let row = 0; row < N; row++) {
        for (let col = 0; col < N; col++) {
          const x = (col + 0.5) / N;
          const y = 1 - (row + 0.5) / N; // rows top to bottom, texture y up
          const hx = A * k * Math.cos(k * x) * Math.cos(k * y);
          const hy = -A * k * Math.sin(k * x) * Math.sin(k * y);
          const l = Math.hypot(s * hx, s * hy, 1);
          const expected: V = [(-s * hx) / l, (-s * hy) / l, 1 / l];
          worst = Math.max(worst, angle(decoded(n, row * N + col, flipY), expected));
          tilt += angle(expected, [0, 0, 1]);
        }
      }
    }
    expect(tilt / (2 * N * N)).toBeGreaterThan(15);
    expect(worst).toBeLessThan(1);
  });
});
