// Uniform bindings: generated names, values converted to the uniform's type, ramps as
// four uniforms, and uniformValues() recomputing values for an edited document.
import { describe, expect, it } from 'vitest';
import { compile } from '../../src/compiler/compile';
import { uniformValue, rampUniforms } from '../../src/compiler/uniformValue';
import { uniformValues } from '../../src/compiler/uniformValues';
import type { GraphDocument, RampValue } from '../../src/graph/types';
import { codeNode, doc, edge, group, node } from './docs';

describe('uniformValue', () => {
  it('converts like the wire table: splat, average, truncate, z = 0, alpha = 1', () => {
    expect(uniformValue('vec3', 2)).toEqual([2, 2, 2]);
    expect(uniformValue('float', [1, 2, 6, 100])).toBe(3);
    expect(uniformValue('vec2', [1, 2, 3])).toEqual([1, 2]);
    expect(uniformValue('vec3', [1, 2])).toEqual([1, 2, 0]);
    expect(uniformValue('vec4', [1, 2, 3])).toEqual([1, 2, 3, 1]);
    expect(uniformValue('int', 2.7)).toBe(2);
    expect(uniformValue('bool', 0)).toBe(false);
    expect(uniformValue('float', true)).toBe(1);
    expect(uniformValue('float', undefined)).toBe(0);
    expect(uniformValue('float', Number.NaN)).toBe(0);
  });

  it('clamps to hard limits and reads enum choices by label or value', () => {
    expect(uniformValue('float', 20, { min: 0, max: 16 })).toBe(16);
    expect(uniformValue('vec3', [-1, 5, 2], { min: 0, max: 4 })).toEqual([0, 4, 2]);
    const spec = {
      options: [
        { value: 0, label: 'Less' },
        { value: 3, label: 'Not equal' },
      ],
    };
    expect(uniformValue('int', 'Not equal', spec)).toBe(3);
    expect(uniformValue('int', '3', spec)).toBe(3);
  });

  it('ramps: stops sorted, 16 slots padded with the last stop, count and mode', () => {
    const ramp: RampValue = {
      interpolation: 'smooth',
      stops: [
        { pos: 0.8, color: [1, 0, 0, 1] },
        { pos: 0.2, color: [0, 0, 1, 0.5] },
      ],
    };
    const u = rampUniforms(ramp);
    expect(u.count).toBe(2);
    expect(u.mode).toBe(2);
    expect(u.positions.slice(0, 3)).toEqual([0.2, 0.8, 0.8]);
    expect(u.positions).toHaveLength(16);
    expect(u.colors.slice(0, 12)).toEqual([0, 0, 1, 0.5, 1, 0, 0, 1, 1, 0, 0, 1]);
    expect(u.colors).toHaveLength(64);
  });
});

const RAMP_CODE =
  'vec4 f(float t, vec4 r_colors[16], float r_positions[16], int r_count, int r_mode) { return r_colors[0] * float(r_count + r_mode) * r_positions[0] * t; }';

describe('bindings', () => {
  it('a ramp parameter is four uniforms bound to the one parameter', () => {
    const ramp: RampValue = {
      interpolation: 'constant',
      stops: [
        { pos: 0, color: [0, 0, 0, 1] },
        { pos: 0.5, color: [1, 1, 1, 1] },
        { pos: 1, color: [1, 0, 0, 1] },
      ],
    };
    const r = compile(doc([codeNode('c', RAMP_CODE, { r: ramp })]), { target: { kind: 'node', node: 'c' } });
    expect(r.uniforms.map((u) => [u.name, u.type, u.param])).toEqual([
      ['u_n0_i0', 'float', 't'],
      ['u_n0_i1_colors', 'vec4[16]', 'r'],
      ['u_n0_i1_positions', 'float[16]', 'r'],
      ['u_n0_i1_count', 'int', 'r'],
      ['u_n0_i1_mode', 'int', 'r'],
    ]);
    expect(r.uniforms[3].value).toBe(3);
    expect(r.uniforms[4].value).toBe(1);
    expect(r.source).toContain('uniform vec4 u_n0_i1_colors[16];');
    expect(r.source).toContain('uniform float u_n0_i1_positions[16];');
  });

  it('uniformValues reads new values, root and group-inner, without compiling', () => {
    const G = group(
      'G',
      [],
      [{ name: 'y', type: 'float' }],
      [node('k', 'math/add', { params: { a: 1, b: 2 } }), node('out', 'group/output')],
      [edge('k.out', 'out.y')],
    );
    const d: GraphDocument = doc(
      [node('g', 'group', { group: 'G' }), node('a', 'math/add', { params: { b: 0.5 } }), node('o', 'output/surface')],
      [edge('g.y', 'a.a'), edge('a.out', 'o.color')],
      { G },
    );
    const r = compile(d);
    const edited: GraphDocument = {
      ...d,
      nodes: d.nodes.map((n) => (n.id === 'a' ? { ...n, params: { b: 7 } } : n)),
      groups: { G: { ...G, nodes: G.nodes.map((n) => (n.id === 'k' ? { ...n, params: { a: -3 } } : n)) } },
    };
    const values = Object.fromEntries(
      uniformValues(edited, r).map((u) => [`${u.group ?? ''}/${u.node}.${u.param}`, u.value]),
    );
    // b of the inner node was removed from params: back to the definition default (0).
    expect(values).toEqual({ '/a.b': 7, 'G/k.a': -3, 'G/k.b': 0 });
  });

  it('the source never contains ids, labels, group names or interface port names', () => {
    const G = group(
      'grpQZX',
      [{ name: 'portQZX', type: 'float' }],
      [{ name: 'outQZX', type: 'float' }],
      [
        node('innerQZX', 'group/input', { label: 'labelQZX' }),
        node('addQZX', 'math/add'),
        node('outNodeQZX', 'group/output'),
      ],
      [edge('innerQZX.portQZX', 'addQZX.a'), edge('addQZX.out', 'outNodeQZX.outQZX')],
    );
    const d = doc(
      [
        node('instQZX', 'group', { group: 'grpQZX', label: 'labelQZX' }),
        node('addRootQZX', 'math/add', { label: 'labelQZX' }),
        node('outputQZX', 'output/surface'),
      ],
      [edge('instQZX.outQZX', 'addRootQZX.a'), edge('addRootQZX.out', 'outputQZX.color')],
      { grpQZX: { ...G, name: 'nameQZX' } },
    );
    for (const r of [
      compile(d),
      compile(d, { stage: 'vertex' }),
      compile(d, { target: { kind: 'node', node: 'addQZX', path: ['instQZX'] } }),
    ]) {
      expect(r.diagnostics).toEqual([]);
      expect(r.source).not.toMatch(/QZX/);
    }
  });

  it('uniform names never contain user strings', () => {
    const d = doc([codeNode('userId', 'float userFunction(float userParam) { return userParam; }', { userParam: 1 })]);
    const r = compile(d, { target: { kind: 'node', node: 'userId' } });
    for (const u of r.uniforms) expect(u.name).not.toMatch(/user/);
  });
});
