import { execFileSync } from 'node:child_process';
import { describe, expect, it } from 'vitest';
import { NO_DISPLACEMENT } from '../../src/render/litSolid';
import { displacedVertexShader } from '../../src/render/preview/displacedVertexShader';
import {
  meshVertexShader,
  sliceVertexShader,
  sampleVertexShader,
  shapeVertexShader,
} from '../../src/render/vertexShaders';

/** glslangValidator's verdict on a vertex shader ('' when valid). */
function validate(source: string): string {
  try {
    execFileSync('glslangValidator', ['--stdin', '-S', 'vert'], { input: source, encoding: 'utf8' });
    return '';
  } catch (e) {
    return String((e as { stdout?: string }).stdout ?? e);
  }
}

describe('vertex shaders', () => {
  it('are valid GLSL ES 3.00', () => {
    expect(validate(sliceVertexShader())).toBe('');
    expect(validate(sampleVertexShader())).toBe('');
    expect(validate(shapeVertexShader())).toBe('');
    expect(
      validate(
        shapeVertexShader(
          'uniform float u_amount;\nfloat tg_displacement() { return u_amount * sin(tg_position.x + tg_time); }',
        ),
      ),
    ).toBe('');
  });

  it("a user mesh's shaders are valid and evaluate the texture at tg_textureSpace * a_position, drawn at tg_model", () => {
    const chunk =
      'uniform float u_amount;\nfloat tg_displacement() { return u_amount * sin(tg_position.x + tg_time); }';
    for (const source of [
      meshVertexShader(),
      meshVertexShader(chunk),
      displacedVertexShader(NO_DISPLACEMENT, { mesh: true }),
      displacedVertexShader(`${NO_DISPLACEMENT}uniform float u_amount;\n`, { mesh: true }),
    ]) {
      expect(validate(source)).toBe('');
      expect(source).toContain('tg_position = (tg_textureSpace * vec4(a_position');
      expect(source).toMatch(/tg_viewProjection \* \(?(vec4\(p, 1\.0\)|tg_model \*)/);
    }
    expect(meshVertexShader()).not.toContain('tg_displacement');
  });

  it("accept the compiler's vertex stage without main(), or a bare chunk declaring tg_time itself", () => {
    const prefix =
      '#version 300 es\nprecision highp float;\nout vec3 tg_position;\nout vec3 tg_normal;\nout vec2 tg_uv;\nuniform float tg_time;\nuniform float u_n0_amount;\nfloat tg_displacement() { return u_n0_amount * tg_position.y + tg_time; }\n';
    const full = shapeVertexShader(prefix);
    expect(full.startsWith(prefix)).toBe(true);
    expect(full.match(/#version/g)).toHaveLength(1);
    expect(full.match(/out vec3 tg_position/g)).toHaveLength(1);
    expect(validate(full)).toBe('');
    const bare = shapeVertexShader('uniform float tg_time;\nfloat tg_displacement() { return tg_time; }');
    expect(bare.match(/uniform float tg_time/g)).toHaveLength(1);
    expect(validate(bare)).toBe('');
  });

  it('bake a fixed slice depth in as a literal of the same 32-bit value', () => {
    for (const [depth, literal] of [
      [0, '0.0'],
      [2, '2.0'],
      [-0.25, '-0.25'],
      [0.1, String(Math.fround(0.1))],
      [1e-8, String(Math.fround(1e-8))],
    ] as const) {
      const source = sliceVertexShader(depth);
      expect(source).toContain(`vec3(tg_sliceRect.xy + a_uv * tg_sliceRect.zw, ${literal})`);
      expect(source).not.toContain('tg_sliceDepth');
      expect(validate(source)).toBe('');
      expect(Math.fround(Number(literal))).toBe(Math.fround(depth));
    }
    expect(() => sliceVertexShader(Number.NaN)).toThrow(/finite/);
  });

  it('reject nothing silently: a broken chunk fails validation', () => {
    expect(validate(shapeVertexShader('float tg_displacement() { return nope; }'))).toMatch(/nope/);
  });
});
