/** WebGL2Device on Chromium's WebGL2 (SwiftShader): counts, uniform uploads, targets, meshes, context loss. */
import { expect, test } from '@playwright/test';
import { openHarness } from './openHarness';

test.beforeEach(async ({ page }) => {
  await openHarness(page);
});

test('counts compiles and links, and reports which stage failed with the driver log', async ({ page }) => {
  const r = await page.evaluate(() => {
    const device = new window.renderModules.WebGL2Device(new OffscreenCanvas(4, 4));
    const vs = '#version 300 es\nin vec3 a_position;\nvoid main() { gl_Position = vec4(a_position, 1.0); }';
    const fs = '#version 300 es\nprecision highp float;\nout vec4 c;\nvoid main() { c = vec4(1.0); }';
    const s0 = device.stats;
    const ok = device.createProgram(vs, fs);
    const s1 = device.stats;
    const badFragment = device.createProgram(vs, fs.replace('vec4(1.0)', 'vec3(1.0)'));
    const badVertex = device.createProgram(vs.replace('vec4(a_position, 1.0)', 'a_position'), fs);
    return { ok: ok.ok, s0, s1, s2: device.stats, badFragment, badVertex };
  });
  expect(r.ok).toBe(true);
  expect(r.s1.shaderCompiles - r.s0.shaderCompiles).toBe(2);
  expect(r.s1.programLinks - r.s0.programLinks).toBe(1);
  expect(r.s2.programLinks).toBe(3);
  expect(r.badFragment).toMatchObject({ ok: false, error: { stage: 'fragment' } });
  expect(r.badVertex).toMatchObject({ ok: false, error: { stage: 'vertex' } });
  // ANGLE's log names the line: what mapGlslLog needs.
  expect((r.badFragment as { error: { log: string } }).error.log).toMatch(/ERROR: 0:4/);
});

test('uploads every uniform kind, reads RGBA32F unclamped, and looks each location up once', async ({ page }) => {
  const r = await page.evaluate(() => {
    const device = new window.renderModules.WebGL2Device(new OffscreenCanvas(4, 4));
    const gl = device.gl;
    let lookups = 0;
    const lookup = gl.getUniformLocation.bind(gl);
    gl.getUniformLocation = (p: WebGLProgram, n: string) => (lookups++, lookup(p, n));
    const vs =
      '#version 300 es\nin vec3 a_position;\nin vec2 a_uv;\nout vec2 uv;\nvoid main() { uv = a_uv; gl_Position = vec4(a_position, 1.0); }';
    const fs = `#version 300 es
precision highp float;
precision highp int;
uniform float uf; uniform vec2 u2; uniform vec3 u3; uniform vec4 u4; uniform int ui; uniform bool ub;
uniform mat3 m3; uniform mat4 m4; uniform float fa[16]; uniform vec4 va[16]; uniform int which;
out vec4 c;
void main() {
  if (which == 0) c = vec4(uf, u2.y, u3.z, u4.w);
  else if (which == 1) c = vec4(float(ui), ub ? 1.0 : 0.0, m3[2][1], m4[3][0]);
  else c = vec4(fa[0], fa[15], va[0].x, va[15].w);
}`;
    const result = device.createProgram(vs, fs);
    if (!result.ok) throw new Error(result.error.log);
    // A full-screen triangle pair, indexed.
    const mesh = device.createMesh({
      positions: new Float32Array([-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0]),
      normals: new Float32Array(12),
      uvs: new Float32Array([0, 0, 1, 0, 1, 1, 0, 1]),
      indices: new Uint32Array([0, 1, 2, 0, 2, 3]),
    });
    const target = device.createTarget(2, 2, 'rgba32f');
    const fa = Array.from({ length: 16 }, (_, i) => i * 10 - 40);
    const va = Array.from({ length: 64 }, (_, i) => i * 0.5);
    const m3 = [1, 2, 3, 4, 5, 6, 7, 8, 9];
    const m4 = Array.from({ length: 16 }, (_, i) => i + 100);
    const uniforms = (which: number) => ({
      uf: { type: 'float' as const, value: -2.5 },
      u2: { type: 'vec2' as const, value: [0, 7.25] },
      u3: { type: 'vec3' as const, value: new Float32Array([0, 0, 1e6]) },
      u4: { type: 'vec4' as const, value: [0, 0, 0, 0.125] },
      ui: { type: 'int' as const, value: 42.9 },
      ub: { type: 'bool' as const, value: true },
      m3: { type: 'mat3' as const, value: m3 },
      m4: { type: 'mat4' as const, value: m4 },
      fa: { type: 'float[16]' as const, value: fa },
      va: { type: 'vec4[16]' as const, value: va },
      which: { type: 'int' as const, value: which },
      absent: { type: 'float' as const, value: 1 },
    });
    const rows: number[][] = [];
    for (const which of [0, 1, 2]) {
      device.draw({ program: result.program, mesh, target, uniforms: uniforms(which), clear: [0, 0, 0, 0] });
      rows.push(Array.from(device.readPixels(target, [1, 1, 1, 1])));
    }
    for (let i = 0; i < 10; i++) device.draw({ program: result.program, mesh, target, uniforms: uniforms(0) });
    return { rows, lookups, names: Object.keys(uniforms(0)).length, draws: device.stats.draws };
  });
  expect(r.rows[0]).toEqual([-2.5, 7.25, 1e6, 0.125]);
  // int truncates, bool is 1, mat3 column 2 row 1 = 8, mat4 column 3 row 0 = 112.
  expect(r.rows[1]).toEqual([42, 1, 8, 112]);
  expect(r.rows[2]).toEqual([-40, 110, 0, 31.5]);
  // Each name once per program, including the one the shader does not have.
  expect(r.lookups).toBe(r.names);
  expect(r.draws).toBe(13);
});

test('writes and reads back every attachment of a multiple-render-target draw: RGBA8 and RGBA32F, each its own values', async ({
  page,
}) => {
  const r = await page.evaluate(() => {
    const device = new window.renderModules.WebGL2Device(new OffscreenCanvas(4, 4));
    const vs = '#version 300 es\nin vec3 a_position;\nvoid main() { gl_Position = vec4(a_position, 1.0); }';
    const fs = `#version 300 es
precision highp float;
layout(location = 0) out vec4 c0;
layout(location = 1) out vec4 c1;
layout(location = 2) out vec4 c2;
void main() {
  vec2 p = floor(gl_FragCoord.xy);
  c0 = vec4(p.x / 255.0, p.y / 255.0, 0.2, 1.0);
  c1 = vec4(p.x * 1000.5, -p.y, 1e-7, 3.0e38);
  c2 = vec4(1.0 - p.x / 255.0, 0.0, p.y / 255.0, 0.5);
}`;
    const result = device.createProgram(vs, fs);
    if (!result.ok) throw new Error(result.error.log);
    const mesh = device.createMesh({
      positions: new Float32Array([-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0]),
      normals: new Float32Array(12),
      uvs: new Float32Array(8),
      indices: new Uint32Array([0, 1, 2, 0, 2, 3]),
    });
    const target = device.createTarget(3, 2, ['rgba8', 'rgba32f', 'rgba8']);
    device.draw({ program: result.program, mesh, target, uniforms: {}, clear: [0, 0, 0, 0] });
    const read = (a: number) => Array.from(device.readPixels(target, undefined, a));
    let refused = '';
    try {
      device.readPixels(target, undefined, 3);
    } catch (e) {
      refused = (e as Error).message;
    }
    return { attachments: target.attachments, a0: read(0), a1: read(1), a2: read(2), refused };
  });
  expect(r.attachments).toEqual(['rgba8', 'rgba32f', 'rgba8']);
  for (let y = 0; y < 2; y++) {
    for (let x = 0; x < 3; x++) {
      const i = (y * 3 + x) * 4;
      expect(r.a0.slice(i, i + 4)).toEqual([x, y, 51, 255]);
      expect(r.a1.slice(i, i + 4)).toEqual([x * 1000.5, -y, Math.fround(1e-7), Math.fround(3e38)]);
      expect(r.a2.slice(i, i + 4)).toEqual([255 - x, 0, y, 128]);
    }
  }
  expect(r.refused).toMatch(/attachments 0 to 2, not 3/);
});

test('draws points and non-indexed triangles, and reads RGBA8 rows bottom to top', async ({ page }) => {
  const r = await page.evaluate(() => {
    const device = new window.renderModules.WebGL2Device(new OffscreenCanvas(4, 4));
    const vs =
      '#version 300 es\nin vec3 a_position;\nin vec3 a_normal;\nout vec3 n;\nvoid main() { n = a_normal; gl_Position = vec4(a_position, 1.0); gl_PointSize = 1.0; }';
    const fs = '#version 300 es\nprecision highp float;\nin vec3 n;\nout vec4 c;\nvoid main() { c = vec4(n, 1.0); }';
    const p = device.createProgram(vs, fs);
    if (!p.ok) throw new Error(p.error.log);
    const target = device.createTarget(4, 4, 'rgba8');
    // The bottom-left pixel's centre in clip space is (-0.75, -0.75).
    const points = device.createMesh({
      positions: new Float32Array([-0.75, -0.75, 0]),
      normals: new Float32Array([1, 0, 0]),
      uvs: new Float32Array(2),
      mode: 'points',
    });
    device.draw({ program: p.program, mesh: points, target, uniforms: {}, clear: [0, 0, 1, 1] });
    const afterPoint = Array.from(device.readPixels(target));
    // A triangle over the top half only.
    const tri = device.createMesh({
      positions: new Float32Array([-1, 0, 0, 3, 0, 0, -1, 4, 0]),
      normals: new Float32Array([0, 1, 0, 0, 1, 0, 0, 1, 0]),
      uvs: new Float32Array(6),
    });
    device.draw({ program: p.program, mesh: tri, target, uniforms: {}, clear: [0, 0, 0, 1] });
    const afterTri = Array.from(device.readPixels(target));
    return { afterPoint, afterTri };
  });
  const px = (data: number[], x: number, y: number) => data.slice((y * 4 + x) * 4, (y * 4 + x) * 4 + 4);
  expect(px(r.afterPoint, 0, 0)).toEqual([255, 0, 0, 255]);
  expect(px(r.afterPoint, 1, 0)).toEqual([0, 0, 255, 255]);
  // Rows 0-1 (bottom) are clear, rows 2-3 (top) green.
  expect(px(r.afterTri, 2, 0)).toEqual([0, 0, 0, 255]);
  expect(px(r.afterTri, 2, 3)).toEqual([0, 255, 0, 255]);
});

test('keeps handles valid across a context loss and rebuilds what they need', async ({ page }) => {
  const r = await page.evaluate(async () => {
    const device = new window.renderModules.WebGL2Device(new OffscreenCanvas(4, 4));
    const events: string[] = [];
    device.onContextEvent((e) => events.push(e));
    const vs = '#version 300 es\nin vec3 a_position;\nvoid main() { gl_Position = vec4(a_position, 1.0); }';
    const fs = '#version 300 es\nprecision highp float;\nuniform vec4 col;\nout vec4 c;\nvoid main() { c = col; }';
    const p = device.createProgram(vs, fs);
    if (!p.ok) throw new Error(p.error.log);
    const mesh = device.createMesh({
      positions: new Float32Array([-1, -1, 0, 3, -1, 0, -1, 3, 0]),
      normals: new Float32Array(9),
      uvs: new Float32Array(6),
    });
    const target = device.createTarget(2, 2, 'rgba8');
    const draw = (g: number) =>
      device.draw({ program: p.program, mesh, target, uniforms: { col: { type: 'vec4', value: [0, g, 0, 1] } } });
    draw(1);
    const before = Array.from(device.readPixels(target, [0, 0, 1, 1]));
    const ext = device.gl.getExtension('WEBGL_lose_context')!;
    await new Promise<void>((resolve) => {
      // Continue after the dispatch: the browser reads preventDefault only once every listener has run.
      device.canvas.addEventListener('webglcontextlost', () => setTimeout(resolve, 0), { once: true });
      ext.loseContext();
    });
    const lost = device.lost;
    draw(0.5); // skipped, no throw
    const failed = device.createProgram(vs, fs);
    const links = device.stats.programLinks;
    await new Promise<void>((resolve) => {
      device.canvas.addEventListener('webglcontextrestored', () => setTimeout(resolve, 0), { once: true });
      ext.restoreContext();
    });
    draw(0.5);
    const after = Array.from(device.readPixels(target, [0, 0, 1, 1]));
    return {
      before,
      after,
      lost,
      events,
      failed,
      linksRebuilt: device.stats.programLinks - links,
      lostNow: device.lost,
    };
  });
  expect(r.before).toEqual([0, 255, 0, 255]);
  expect(r.lost).toBe(true);
  expect(r.failed).toMatchObject({ ok: false, error: { stage: 'link' } });
  expect(r.events).toEqual(['lost', 'restored']);
  expect(r.lostNow).toBe(false);
  // The program came back on its first draw after the restore, from its kept sources.
  expect(r.linksRebuilt).toBe(1);
  expect(r.after).toEqual([0, 128, 0, 255]);
});
