// What a code node may name: library dependencies come from its function calls only
// (a parameter or local named like a library function pulls nothing in), a library
// function with settings gets its definition's defaults, and any name that is not its
// own, a GLSL built-in, a library function or tg_footprint is an error at its line.
import { describe, expect, it } from 'vitest';
import { compile } from '../../src/compiler/compile';
import { resolvePorts } from '../../src/compiler/resolvePorts';
import type { CompileResult } from '../../src/compiler/types';
import { validateGlsl } from '../../src/node/glslang';
import { codeNode, doc, edge, errorsOf, group, node } from './docs';

/** input/position -> code node c -> output/surface, compiled for the output. */
function throughCode(code: string): CompileResult {
  return compile(
    doc(
      [node('pos', 'input/position'), codeNode('c', code), node('o', 'output/surface')],
      [edge('pos.out', 'c.p'), edge('c.out', 'o.color')],
    ),
  );
}

/** Names of the functions a source defines. */
function definedFunctions(source: string): string[] {
  return [...source.matchAll(/^\w+ (\w+)\([^;]*\) \{/gm)].map((m) => m[1]);
}

describe('library dependencies of code nodes come from calls', () => {
  it('a parameter named like a library function pulls nothing in (regression: turbulence without its basis)', () => {
    const r = throughCode('float f(vec3 p, float turbulence) { return p.x + turbulence; }');
    expect(errorsOf(r)).toEqual([]);
    expect(definedFunctions(r.source)).not.toContain('turbulence');
    expect(r.source).not.toContain('basis_noise');
    expect(validateGlsl(r.source).ok).toBe(true);
  });

  it('nor does a local, or a name in a comment', () => {
    const r = throughCode(
      '// perlin3 would be too smooth here\nfloat f(vec3 p) {\n    float perlin3 = p.x * 2.0;\n    float fbm = perlin3 + 1.0;\n    return fbm;\n}',
    );
    expect(errorsOf(r)).toEqual([]);
    expect(definedFunctions(r.source).filter((n) => /perlin|fbm|basis/.test(n))).toEqual([]);
    expect(validateGlsl(r.source).ok).toBe(true);
  });

  it('a call pulls in the function and what it calls', () => {
    const r = throughCode('float f(vec3 p) { return perlin3(p * 4.0) * 0.5 + 0.5; }');
    expect(errorsOf(r)).toEqual([]);
    expect(definedFunctions(r.source)).toEqual(expect.arrayContaining(['perlin3', 'tg_perlin_fade']));
    expect(validateGlsl(r.source).ok).toBe(true);
  });

  it("a called library function with settings gets its definition's default option under its own name", () => {
    for (const [fn, args, basis] of [
      ['fbm', 'p, 0.0, 4.0, 2.0, 0.5, vec3(0.0), true', 'basis_perlin3'],
      ['turbulence', 'p, 0.0, 4.0, 2.0, 0.5, vec3(0.0), true', 'basis_perlin3'],
      ['domain_warp', 'p, 0.5, 2.0', 'perlin3'],
    ] as const) {
      const r = compile(
        doc(
          [
            node('pos', 'input/position'),
            codeNode('c', `vec3 f(vec3 p) { return vec3(${fn}(${args})); }`),
            node('o', 'output/surface'),
          ],
          [edge('pos.out', 'c.p'), edge('c.out', 'o.color')],
        ),
      );
      expect(errorsOf(r), fn).toEqual([]);
      expect(definedFunctions(r.source), fn).toEqual(expect.arrayContaining([fn, basis]));
      expect(r.source, fn).not.toMatch(/\b(?:basis_noise|warp_noise)\s*\(/); // comments may name them
      expect(validateGlsl(r.source).ok, fn).toBe(true);
    }
  });

  it('the same function from a code node and from a node with another setting: two copies, both valid', () => {
    const d = doc(
      [
        node('pos', 'input/position'),
        node('n', 'fractal/fbm', { settings: { basis: 'simplex3' } }),
        codeNode('c', 'float f(vec3 p, float q) { return q + fbm(p, 0.0, 4.0, 2.0, 0.5, vec3(0.0), true); }'),
        node('o', 'output/surface'),
      ],
      [edge('pos.out', 'n.p'), edge('pos.out', 'c.p'), edge('n.out', 'c.q'), edge('c.out', 'o.color')],
    );
    const r = compile(d);
    expect(errorsOf(r)).toEqual([]);
    expect(definedFunctions(r.source)).toEqual(
      expect.arrayContaining(['fbm', 'fbm_simplex3', 'basis_perlin3', 'basis_simplex3']),
    );
    expect(validateGlsl(r.source).ok).toBe(true);
  });

  it('a setting placeholder is not callable: an error at its line', () => {
    const r = throughCode('float f(vec3 p) {\n    return basis_noise(vec4(p, 0.0), vec3(0.0));\n}');
    expect(r.source).toBe('');
    expect(r.diagnostics).toMatchObject([
      { severity: 'error', code: 'code-undeclared', node: 'c', line: 2, jsonPath: ['nodes', 1, 'code'] },
    ]);
    expect(r.diagnostics[0].message).toMatch(/basis_noise.*setting/);
  });
});

describe('names a code node may not use', () => {
  const cases: [string, string, string, number][] = [
    ['reads tg_position', 'float f(vec3 p) {\n    return p.x + tg_position.y;\n}', 'code-forbidden', 2],
    ['reads tg_uv', 'float f(vec3 p) {\n    float a = p.x;\n    return a + tg_uv.x;\n}', 'code-forbidden', 3],
    ['reads tg_normal', 'float f(vec3 p) { return dot(p, tg_normal); }', 'code-forbidden', 1],
    ['reads tg_time', 'float f(vec3 p) {\n    return sin(p.x + tg_time);\n}', 'code-forbidden', 2],
    [
      'writes tg_fragColor',
      'float f(vec3 p) {\n    tg_fragColor = vec4(p, 1.0);\n    return 0.0;\n}',
      'code-forbidden',
      2,
    ],
    ['reads a generated uniform', 'float f(vec3 p) {\n    return p.x * u_n0_scale;\n}', 'code-forbidden', 2],
    [
      'reads tg_time before declaring a local of that name',
      'float f(vec3 p) {\n    float y = tg_time;\n    float tg_time = 1.0;\n    return y + tg_time;\n}',
      'code-forbidden',
      2,
    ],
    [
      'names an unknown variable',
      'float f(vec3 p) {\n    float a = p.x;\n    return a + undefined_value;\n}',
      'code-undeclared',
      3,
    ],
    ['calls an unknown function', 'float f(vec3 p) {\n    return no_such_function(p);\n}', 'code-undeclared', 2],
    ['calls a generated function name', 'float f(vec3 p) {\n    return c0_0(p.x);\n}', 'code-undeclared', 2],
    ['uses an unknown type', 'float f(vec3 p) {\n    Thing t;\n    return p.x;\n}', 'code-undeclared', 2],
    [
      'calls a library function that reads tg_position',
      'float f(vec3 p) {\n    return texture_position().x;\n}',
      'code-forbidden',
      2,
    ],
    [
      'calls a library function that reads tg_time',
      'float f(vec3 p) {\n    return p.x + animation_time();\n}',
      'code-forbidden',
      2,
    ],
    [
      'declares a local with a generated function name',
      'float g(float x) { return x; }\nfloat f(vec3 p) {\n    float c0_0 = p.x;\n    return g(c0_0);\n}',
      'code-forbidden',
      3,
    ],
  ];
  for (const [what, code, diagnostic, line] of cases) {
    it(`an error when it ${what}, at line ${line}`, () => {
      const r = throughCode(code);
      expect(r.source).toBe('');
      expect(r.diagnostics).toHaveLength(1);
      expect(r.diagnostics[0]).toMatchObject({
        severity: 'error',
        code: diagnostic,
        node: 'c',
        path: [],
        line,
        jsonPath: ['nodes', 1, 'code'],
      });
    });
  }

  it('the message says how to get the value through a port', () => {
    expect(throughCode('float f(vec3 p) { return tg_time; }').diagnostics[0].message).toMatch(/parameter.*Time node/);
    expect(throughCode('float f(vec3 p) { return tg_position.x; }').diagnostics[0].message).toMatch(
      /parameter.*Position node/,
    );
    expect(throughCode('float f(vec3 p) { return p.x + nope; }').diagnostics[0].message).toMatch(
      /unknown identifier "nope"/,
    );
  });

  it('every problem is reported, in line order', () => {
    const r = throughCode(
      'float f(vec3 p) {\n    float a = tg_time;\n    float b = missing(a);\n    return a + b + tg_uv.x;\n}',
    );
    expect(r.diagnostics.map((d) => `${d.code}@${d.line}`)).toEqual([
      'code-forbidden@2',
      'code-undeclared@3',
      'code-forbidden@4',
    ]);
  });

  it('the node keeps its ports while the names are wrong, so its wires stay', () => {
    const d = doc([codeNode('c', 'float f(vec3 p, float k) { return p.x * k + tg_time; }')]);
    const r = resolvePorts(d.nodes[0], d, { kind: 'root' });
    expect(r.ok && r.ports.inputs.map((p) => p.name)).toEqual(['p', 'k']);
  });

  it("inside a group, the error names the instance path and the definition's JSON path", () => {
    const G = group(
      'G',
      [{ name: 'x', type: 'vec3' }],
      [{ name: 'y', type: 'float' }],
      [
        node('in', 'group/input'),
        codeNode('inner', 'float f(vec3 p) {\n    return p.x + tg_time;\n}'),
        node('out', 'group/output'),
      ],
      [edge('in.x', 'inner.p'), edge('inner.out', 'out.y')],
    );
    const r = compile(
      doc(
        [node('pos', 'input/position'), node('inst', 'group', { group: 'G' }), node('o', 'output/surface')],
        [edge('pos.out', 'inst.x'), edge('inst.y', 'o.color')],
        { G },
      ),
    );
    expect(r.diagnostics).toMatchObject([
      { code: 'code-forbidden', node: 'inner', path: ['inst'], line: 2, jsonPath: ['groups', 'G', 'nodes', 1, 'code'] },
    ]);
  });

  it('a node the target does not need does not stop the compile', () => {
    const d = doc([codeNode('bad', 'float f() { return tg_time; }'), node('a', 'math/add')]);
    expect(errorsOf(compile(d, { target: { kind: 'node', node: 'a' } }))).toEqual([]);
  });
});

describe('names a code node may use', () => {
  it('its parameters, locals, loop variables, own functions, built-ins, gl_ variables and tg_footprint', () => {
    const code = [
      'float helper(float x) { return x * 0.5; }',
      'float f(vec3 p, float k) {',
      '    float a = 1.0, b = a + k;',
      '    float arr[2] = float[2](a, b);',
      '    for (int i = 0; i < arr.length(); i++) { b += arr[i]; }',
      '    { float a = a + 1.0; b += a; }',
      '    float tg_time = 2.0; // a local of that name is not the interface',
      '    float w = tg_footprint(p);',
      '    return helper(b) + mix(a, b, 0.5) + smoothstep(0.0, 1.0, p.y) + gl_FragCoord.x * 0.0 + tg_time + w + perlin3(p);',
      '}',
    ].join('\n');
    const r = compile(
      doc(
        [node('pos', 'input/position'), codeNode('c', code), node('o', 'output/surface')],
        [edge('pos.out', 'c.p'), edge('c.out', 'o.color')],
      ),
    );
    expect(r.diagnostics).toEqual([]);
    expect(validateGlsl(r.source).ok).toBe(true);
  });

  it('genType code may call generic library functions', () => {
    const d = doc(
      [
        node('pos', 'input/position'),
        codeNode('c', 'genType f(genType x) { return add(x, x * 2.0); }'),
        node('o', 'output/surface'),
      ],
      [edge('pos.out', 'c.x'), edge('c.out', 'o.color')],
    );
    const r = compile(d);
    expect(errorsOf(r)).toEqual([]);
    expect(r.source).toMatch(/^vec3 add\(vec3 a, vec3 b\)/m);
    expect(validateGlsl(r.source).ok).toBe(true);
  });
});
