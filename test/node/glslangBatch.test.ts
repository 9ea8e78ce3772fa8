// validateGlslBatch: many shaders per glslangValidator process, same verdicts as one process per shader.
import { describe, expect, it } from 'vitest';
import { validateGlsl, validateGlslBatch, type GlslSource } from '../../src/node/glslang';

const frag = (expr: string) =>
  `#version 300 es\nprecision highp float;\nout vec4 c;\nvoid main() {\n  c = ${expr};\n}\n`;
const vert = (expr: string) => `#version 300 es\nin vec3 a;\nvoid main() {\n  gl_Position = ${expr};\n}\n`;

describe('validateGlslBatch', () => {
  it('gives each shader the verdict and error lines validateGlsl gives it, in order, across processes', async () => {
    const shaders: GlslSource[] = [];
    for (let i = 0; i < 23; i++) {
      if (i % 5 === 1) shaders.push({ source: frag(`vec4(missing${i})`) });
      else if (i % 5 === 3) shaders.push({ source: vert('vec4(fwidth(a), 1.0)'), stage: 'vert' });
      else if (i % 5 === 4) shaders.push({ source: vert(`vec4(a * ${i}.0, 1.0)`), stage: 'vert' });
      else shaders.push({ source: frag(`vec4(${i}.0)`) });
    }
    const batch = await validateGlslBatch(shaders, { perProcess: 4, parallel: 2 });
    expect(batch).toHaveLength(shaders.length);
    shaders.forEach((s, i) => {
      const single = validateGlsl(s.source, s.stage ?? 'frag');
      expect(batch[i].ok, `shader ${i}`).toBe(single.ok);
      expect(batch[i].errors).toEqual(single.errors);
    });
    expect(batch.filter((r) => !r.ok)).toHaveLength(9);
    expect(batch[1].errors[0]).toMatchObject({ line: 5 });
    expect(batch[1].errors[0].message).toContain('missing1');
  });

  it('returns nothing for nothing', async () => {
    expect(await validateGlslBatch([])).toEqual([]);
  });
});
