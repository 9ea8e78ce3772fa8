// validateGlsl runs glslangValidator on GLSL ES 3.00 and reports its errors with lines.
import { describe, expect, it } from 'vitest';
import { parseGlslangLog, validateGlsl } from '../../src/node/glslang';

const OK = '#version 300 es\nprecision highp float;\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n';

describe('validateGlsl', () => {
  it('accepts a valid fragment shader', () => {
    expect(validateGlsl(OK)).toMatchObject({ ok: true, errors: [] });
  });

  it('reports errors with their lines', () => {
    const v = validateGlsl(
      '#version 300 es\nprecision highp float;\nout vec4 c;\nvoid main() {\n  c = vec4(missing);\n}\n',
    );
    expect(v.ok).toBe(false);
    expect(v.errors[0]).toMatchObject({ line: 5 });
    expect(v.errors[0].message).toContain('missing');
  });

  it('validates vertex shaders with stage vert, and rejects fragment-only built-ins there', () => {
    const vert = '#version 300 es\nin vec3 a;\nvoid main() { gl_Position = vec4(a, 1.0); }\n';
    expect(validateGlsl(vert, 'vert').ok).toBe(true);
    expect(validateGlsl(vert, 'frag').ok).toBe(false);
    expect(
      validateGlsl('#version 300 es\nin vec3 a;\nvoid main() { gl_Position = vec4(fwidth(a), 1.0); }\n', 'vert').ok,
    ).toBe(false);
  });

  it('parses glslang logs, skipping summaries', () => {
    expect(
      parseGlslangLog(
        "ERROR: 0:3: 'f' : no matching overloaded function found\nERROR: 0:3: '' : compilation terminated\nERROR: 2 compilation errors.  No code generated.\n",
      ),
    ).toEqual([{ line: 3, message: "'f' : no matching overloaded function found" }]);
  });
});
