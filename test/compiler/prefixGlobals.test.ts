// prefixGlobals renames what a GLSL text declares at file scope, and nothing else: the
// renamed text validates beside a host that declares the old names itself, locals that
// shadow a global keep shadowing it, struct members and swizzles keep their names.
import { describe, expect, it } from 'vitest';
import { prefixGlobals } from '../../src/compiler/prefixGlobals';
import { validateGlsl } from '../../src/node/glslang';

const HEADER = '#version 300 es\nprecision highp float;\nout vec4 colour;\n';

const TEXT = [
  'struct Cell { vec3 centre; float size; };',
  'uniform vec3 offset;',
  'const float A = 1.0, B[2] = float[2](2.0, 3.0);',
  'float scale(float size) { return size * A; } // size is a parameter',
  'float B2(Cell c) { return c.size + c.centre.x; }',
  'float use() {',
  '    float offset = 2.0; /* shadows the uniform */',
  '    Cell c = Cell(vec3(offset), scale(B[1]));',
  '    return B2(c) + offset + length(c.centre.xyz);',
  '}',
].join('\n');

describe('prefixGlobals', () => {
  it('prefixes functions, uniforms, constants and structs, not members, swizzles, parameters or built-ins', () => {
    const out = prefixGlobals(TEXT, 'g_');
    expect(out).toContain('struct g_Cell { vec3 centre; float size; };');
    expect(out).toContain('uniform vec3 g_offset;');
    expect(out).toContain('const float g_A = 1.0, g_B[2] = float[2](2.0, 3.0);');
    expect(out).toContain('float g_scale(float size) { return size * g_A; } // size is a parameter');
    expect(out).toContain('float g_B2(g_Cell c) { return c.size + c.centre.x; }');
    // The local and the uniform get the same new name: the local still shadows the uniform.
    expect(out).toContain('    float g_offset = 2.0; /* shadows the uniform */');
    expect(out).toContain('    g_Cell c = g_Cell(vec3(g_offset), g_scale(g_B[1]));');
    expect(out).toContain('    return g_B2(c) + g_offset + length(c.centre.xyz);');
  });

  it('validates beside a host that declares every old name itself', () => {
    const host =
      'struct Cell { int n; };\nuniform float offset;\nconst int A = 3;\nfloat scale(float x) { return x; }\nfloat use() { return 0.0; }\n';
    const renamed = prefixGlobals(TEXT, 'g_');
    const main = 'void main() { colour = vec4(g_use() + scale(offset) + float(A)); }\n';
    expect(validateGlsl(HEADER + host + TEXT + '\n' + main.replace('g_use', 'use')).ok).toBe(false);
    const r = validateGlsl(HEADER + host + renamed + '\n' + main);
    expect(r.ok, r.ok ? '' : r.log).toBe(true);
  });

  it('renames a 10,000-line text in one pass, every line kept', () => {
    const body = Array.from({ length: 10_000 }, (_, i) => `    s = s * 0.999 + A; // ${i}`);
    const text = ['const float A = 0.5;', 'float f(float s) {', ...body, '    return s;', '}'].join('\n');
    const out = prefixGlobals(text, 'p_');
    expect(out.split('\n')).toHaveLength(10_004);
    expect(out.split('\n')[5000]).toBe('    s = s * 0.999 + p_A; // 4998');
  });
});
