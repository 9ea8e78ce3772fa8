import { afterAll, describe, expect, it } from 'vitest';
import { EglDevice } from '../../src/node/EglDevice';
import { samplePoints } from '../../src/node/samplePoints';
import { sampleVertexShader } from '../../src/render/vertexShaders';

const device = new EglDevice();
afterAll(() => device.dispose());

function program(body: string) {
  const r = device.createProgram(
    sampleVertexShader(),
    `#version 300 es
precision highp float;
in vec3 tg_position;
in vec3 tg_normal;
in vec2 tg_uv;
uniform float tg_time;
uniform float u_k;
out vec4 tg_fragColor;
void main() { ${body} }
`,
  );
  if (!r.ok) throw new Error(r.error.log);
  return r.program;
}

describe('samplePoints', () => {
  it('evaluates exactly one fragment per point, in order, over several rows', () => {
    const points = Array.from({ length: 2500 }, (_, i) => [i * 0.37 - 400, Math.sin(i) * 50, i % 7]);
    const p = program('tg_fragColor = vec4(tg_position.x * u_k + tg_position.y, tg_position.z, 0.0, 1.0);');
    const values = samplePoints(device, p, { u_k: { type: 'float', value: 2 } }, points, 'float');
    expect(values).toHaveLength(points.length);
    values.forEach((v, i) => {
      const [x, y] = points[i].map(Math.fround);
      expect(typeof v).toBe('number');
      expect(v).toBe(Math.fround(Math.fround(x * 2) + y));
    });
  });

  it('returns arrays sized by the output type', () => {
    const p = program('tg_fragColor = vec4(tg_position.zyx, 7.0);');
    expect(samplePoints(device, p, {}, [[1, 2, 3]], 'vec2')).toEqual([[3, 2]]);
    expect(samplePoints(device, p, {}, [[1, 2, 3]], 'vec3')).toEqual([[3, 2, 1]]);
    expect(samplePoints(device, p, {}, [[1, 2, 3]])).toEqual([[3, 2, 1, 7]]);
    expect(samplePoints(device, p, {}, [], 'float')).toEqual([]);
  });

  it('matches a CPU evaluation of a transcendental expression to float precision', () => {
    const p = program('tg_fragColor = vec4(sin(tg_position.x) * exp(-abs(tg_position.y)), 0.0, 0.0, 1.0);');
    const points = Array.from({ length: 1000 }, (_, i) => [(i - 500) / 37, (i % 13) / 5, 0]);
    const values = samplePoints(device, p, {}, points, 'float') as number[];
    values.forEach((v, i) =>
      expect(Math.abs(v - Math.sin(points[i][0]) * Math.exp(-Math.abs(points[i][1])))).toBeLessThan(2e-6),
    );
  });
});
