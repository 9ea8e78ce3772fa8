import { afterAll, describe, expect, it } from 'vitest';
import { EglDevice } from '../../src/node/EglDevice';
import { loadAddon } from '../../src/node/addon';
import { sliceMesh } from '../../src/render/shapes/sliceMesh';
import { pointsMesh } from '../../src/render/shapes/pointsMesh';
import { sliceVertexShader, sampleVertexShader } from '../../src/render/vertexShaders';
import { viewUniforms } from '../../src/render/surfaceView';
import type { UniformInput } from '../../src/render/Device';

const FRAG_HEADER = `#version 300 es
precision highp float;
precision highp int;
in vec3 tg_position;
in vec3 tg_normal;
in vec2 tg_uv;
uniform float tg_time;
out vec4 tg_fragColor;
`;

const device = new EglDevice();
afterAll(() => device.dispose());

function program(fragmentBody: string, vertex = sliceVertexShader()) {
  const result = device.createProgram(vertex, FRAG_HEADER + fragmentBody);
  if (!result.ok) throw new Error(`${result.error.stage}: ${result.error.log}`);
  return result.program;
}

describe('EglDevice', () => {
  it('reports a Mesa renderer with float targets', () => {
    expect(device.info.kind).toBe('mesa-egl');
    expect(device.info.version).toMatch(/OpenGL ES 3\.\d Mesa/);
    expect(device.info.maxRenderbufferSize).toBeGreaterThanOrEqual(4096);
    expect(device.floatTargets).toBe(true);
  });

  it('returns compile and link failures as values with the info log, counting what was issued', () => {
    const before = device.stats;
    const frag = device.createProgram(
      sliceVertexShader(),
      FRAG_HEADER + 'void main() { tg_fragColor = undefined_thing; }',
    );
    expect(frag.ok).toBe(false);
    if (!frag.ok) {
      expect(frag.error.stage).toBe('fragment');
      expect(frag.error.log).toMatch(/undefined_thing/);
    }
    const vert = device.createProgram(
      '#version 300 es\nvoid main() { gl_Position = nope; }',
      FRAG_HEADER + 'void main() {}',
    );
    expect(vert.ok).toBe(false);
    if (!vert.ok) expect(vert.error.stage).toBe('vertex');
    // tg_uv declared vec2 in the fragment stage and vec3 in the vertex stage: only the linker sees it.
    const mismatched = '#version 300 es\nout vec3 tg_uv;\nvoid main() { tg_uv = vec3(1.0); gl_Position = vec4(0.0); }';
    const link = device.createProgram(
      mismatched,
      FRAG_HEADER + 'void main() { tg_fragColor = vec4(tg_uv, 0.0, 1.0); }',
    );
    expect(link.ok).toBe(false);
    if (!link.ok) expect(link.error.stage).toBe('link');
    const after = device.stats;
    expect(after.shaderCompiles - before.shaderCompiles).toBe(2 + 1 + 2);
    expect(after.programLinks - before.programLinks).toBe(1);
  });

  it('reads back a gl_FragCoord gradient pixel-exactly, rows bottom-to-top', () => {
    const target = device.createTarget(64, 32, 'rgba8');
    const mesh = device.createMesh(sliceMesh());
    const p = program('void main() { tg_fragColor = vec4(floor(gl_FragCoord.xy) / 255.0, 0.5, 1.0); }');
    device.draw({ program: p, mesh, target, uniforms: viewUniforms({ shape: 'slice' }, 64, 32), clear: [0, 0, 0, 0] });
    const px = device.readPixels(target) as Uint8Array;
    expect(px).toBeInstanceOf(Uint8Array);
    for (let y = 0; y < 32; y++) {
      for (let x = 0; x < 64; x++) {
        const i = (y * 64 + x) * 4;
        expect([px[i], px[i + 1], px[i + 2], px[i + 3]]).toEqual([x, y, 128, 255]);
      }
    }
    const rect = device.readPixels(target, [10, 20, 3, 2]) as Uint8Array;
    expect(Array.from(rect.subarray(0, 4))).toEqual([10, 20, 128, 255]);
    expect(Array.from(rect.subarray(12, 16))).toEqual([10, 21, 128, 255]);
    device.deleteTarget(target);
    device.deleteMesh(mesh);
    device.deleteProgram(p);
  });

  it('binds MeshData.tangents to a_tangent, and (0, 0, 0, 1) without them', () => {
    const vertex = `#version 300 es
in vec3 a_position;
in vec2 a_uv;
in vec4 a_tangent;
out vec3 tg_position;
out vec3 tg_normal;
out vec2 tg_uv;
out vec4 v_tangent;
void main() {
  v_tangent = a_tangent;
  tg_position = a_position; tg_normal = vec3(0.0); tg_uv = vec2(0.0);
  gl_Position = vec4(a_uv * 2.0 - 1.0, 0.0, 1.0);
}
`;
    const p = program('in vec4 v_tangent;\nvoid main() { tg_fragColor = v_tangent; }', vertex);
    const target = device.createTarget(4, 4, 'rgba8');
    const plain = sliceMesh();
    const tangents = new Float32Array((plain.positions.length / 3) * 4);
    for (let i = 0; i < tangents.length; i += 4) tangents.set([0.2, 0.4, 0.6, 0.8], i);
    for (const [mesh, expected] of [
      [device.createMesh({ ...plain, tangents }), [51, 102, 153, 204]],
      [device.createMesh(plain), [0, 0, 0, 255]],
    ] as const) {
      device.draw({ program: p, mesh, target, uniforms: {}, clear: [1, 1, 1, 1] });
      expect(Array.from((device.readPixels(target) as Uint8Array).subarray(0, 4))).toEqual(expected);
      device.deleteMesh(mesh);
    }
    expect(() => device.createMesh({ ...plain, tangents: new Float32Array(3) })).toThrow(/4 tangent floats per vertex/);
    device.deleteTarget(target);
    device.deleteProgram(p);
  });

  it('keeps 32-bit floats exact through an RGBA32F target', () => {
    const values = [0, 1, -1, 0.1, Math.PI, -123456.789, 1e-7, 3.4e38, -2.5e-30, 0.3333333];
    const points = [];
    for (let i = 0; i + 2 < values.length; i++) points.push([values[i], values[i + 1], values[i + 2]]);
    const width = 4;
    const height = Math.ceil(points.length / width);
    const target = device.createTarget(width, height, 'rgba32f');
    const mesh = device.createMesh(pointsMesh(points));
    const p = program('void main() { tg_fragColor = vec4(tg_position, tg_position.x * 0.5); }', sampleVertexShader());
    device.draw({
      program: p,
      mesh,
      target,
      uniforms: { tg_sampleSize: { type: 'vec2', value: [width, height] } },
      clear: [0, 0, 0, 0],
    });
    const out = device.readPixels(target) as Float32Array;
    expect(out).toBeInstanceOf(Float32Array);
    points.forEach((pt, i) => {
      expect(Array.from(out.subarray(i * 4, i * 4 + 4))).toEqual([
        Math.fround(pt[0]),
        Math.fround(pt[1]),
        Math.fround(pt[2]),
        Math.fround(Math.fround(pt[0]) * 0.5),
      ]);
    });
    device.deleteTarget(target);
    device.deleteMesh(mesh);
  });

  it('uploads every uniform kind', () => {
    const body = `uniform float u_f; uniform vec2 u_v2; uniform vec3 u_v3; uniform vec4 u_v4; uniform int u_i; uniform bool u_b;
uniform mat4 u_m; uniform float u_fa[16]; uniform vec4 u_va[16];
void main() {
  int k = int(tg_position.x);
  vec4 r = vec4(0.0);
  if (k == 0) r = vec4(u_f, u_v2, float(u_i));
  else if (k == 1) r = vec4(u_v3, u_b ? 1.0 : 0.0);
  else if (k == 2) r = u_v4;
  else if (k == 3) r = u_m[2];
  else if (k == 4) r = vec4(u_fa[0], u_fa[7], u_fa[15], 0.0);
  else r = u_va[11];
  tg_fragColor = r;
}`;
    const p = program(body, sampleVertexShader());
    const mesh = device.createMesh(
      pointsMesh([
        [0, 0, 0],
        [1, 0, 0],
        [2, 0, 0],
        [3, 0, 0],
        [4, 0, 0],
        [5, 0, 0],
      ]),
    );
    const target = device.createTarget(6, 1, 'rgba32f');
    const fa = Array.from({ length: 16 }, (_, i) => i * 1.5);
    const va = Array.from({ length: 64 }, (_, i) => i + 0.25);
    const m = Array.from({ length: 16 }, (_, i) => i * 10);
    const uniforms: Record<string, UniformInput> = {
      tg_sampleSize: { type: 'vec2', value: [6, 1] },
      u_f: { type: 'float', value: 0.75 },
      u_v2: { type: 'vec2', value: [2, -3] },
      u_v3: { type: 'vec3', value: new Float32Array([4, 5, 6]) },
      u_v4: { type: 'vec4', value: [7, 8, 9, 10] },
      u_i: { type: 'int', value: 42 },
      u_b: { type: 'bool', value: true },
      u_m: { type: 'mat4', value: m },
      u_fa: { type: 'float[16]', value: fa },
      u_va: { type: 'vec4[16]', value: va },
      u_absent: { type: 'float', value: 1 },
    };
    device.draw({ program: p, mesh, target, uniforms, clear: [0, 0, 0, 0] });
    const out = Array.from(device.readPixels(target));
    expect(out.slice(0, 4)).toEqual([0.75, 2, -3, 42]);
    expect(out.slice(4, 8)).toEqual([4, 5, 6, 1]);
    expect(out.slice(8, 12)).toEqual([7, 8, 9, 10]);
    expect(out.slice(12, 16)).toEqual(m.slice(8, 12));
    expect(out.slice(16, 20)).toEqual([fa[0], fa[7], fa[15], 0]);
    expect(out.slice(20, 24)).toEqual(va.slice(44, 48));
  });

  it('refuses impossible targets and bad arguments with errors, never aborting', () => {
    const max = device.info.maxRenderbufferSize;
    expect(() => device.createTarget(max + 1, 4, 'rgba8')).toThrow(/GL_MAX_RENDERBUFFER_SIZE/);
    expect(() => device.createTarget(0, 4, 'rgba8')).toThrow(RangeError);
    expect(() => device.createTarget(2.5, 4, 'rgba8')).toThrow(RangeError);
    const native = new (loadAddon().Context)();
    expect(() => native.createTarget(max * 2, 1, 0, false)).toThrow(/GL_MAX_RENDERBUFFER_SIZE/);
    expect(() => native.readPixels(12345, 0, 0, 1, 1, new Uint8Array(4), 1)).toThrow(/unknown or deleted target/);
    const t = native.createTarget(4, 4, 0, false);
    expect(() => native.readPixels(t, 0, 0, 4, 4, new Uint8Array(8), 4)).toThrow(/too small/);
    expect(() => native.readPixels(t, 3, 0, 4, 4, new Uint8Array(64), 4)).toThrow(RangeError);
    expect(() => native.readPixels(t, 0, 0, 4, 4, new Float32Array(64), 4)).toThrow(TypeError);
    expect(() => (native.createProgram as (a: unknown, b: unknown) => unknown)(1, null)).toThrow(TypeError);
    expect(() => native.createMesh(new Float32Array(9), new Float32Array(9), new Float32Array(5), null)).toThrow(
      /disagree/,
    );
    expect(() =>
      native.createMesh(new Float32Array(9), new Float32Array(9), new Float32Array(6), Uint32Array.of(0, 1, 3)),
    ).toThrow(/out of range/);
    const mesh = native.createMesh(new Float32Array(9), new Float32Array(9), new Float32Array(6), null);
    expect(() => native.drawMesh(mesh, 0, 4, false)).toThrow(/exceeds/);
    expect(() => native.drawMesh(mesh, 0, 3, true)).toThrow(/exceeds/);
    native.dispose();
    expect(() => native.info()).toThrow(/disposed/);
  });

  it('throws a clear error after dispose', () => {
    const d = new EglDevice();
    d.dispose();
    expect(() => d.createTarget(4, 4, 'rgba8')).toThrow(/disposed/);
    d.dispose();
  });
});
