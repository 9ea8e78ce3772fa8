// The vertex stage: `float tg_displacement()` for the graph's displacement, valid in a
// vertex shader, with uniform names that agree with the fragment stage of the same graph.
import { describe, expect, it } from 'vitest';
import { compile } from '../../src/compiler/compile';
import { validateGlsl } from '../../src/node/glslang';
import { doc, edge, group, node } from './docs';

const G = group(
  'G',
  [{ name: 'x', type: 'float' }],
  [{ name: 'y', type: 'float' }],
  [node('in', 'group/input'), node('s', 'math/add', { params: { b: 0.1 } }), node('out', 'group/output')],
  [edge('in.x', 's.a'), edge('s.out', 'out.y')],
);
const d = doc(
  [
    node('p', 'input/position'),
    node('n', 'fractal/fbm'),
    node('g', 'group', { group: 'G' }),
    node('shared', 'math/add', { params: { b: 0.5 } }),
    node('o', 'output/surface'),
  ],
  [
    edge('p.out', 'n.p'),
    edge('n.out', 'shared.a'),
    edge('shared.out', 'g.x'),
    edge('g.y', 'o.displacement'),
    edge('shared.out', 'o.color'),
  ],
  { G },
);

describe('vertex stage', () => {
  it('is a complete vertex shader calling tg_displacement() that glslang accepts', () => {
    const r = compile(d, { stage: 'vertex' });
    expect(r.diagnostics).toEqual([]);
    expect(r.outputType).toBe('float');
    expect(r.source).toMatch(/^float tg_displacement\(\) \{$/m);
    expect(r.source).toContain('gl_Position = tg_modelViewProjection');
    expect(r.source).toContain('float tg_footprint(vec3 p) { return 0.0; }');
    expect(validateGlsl(r.source, 'vert').ok, r.source).toBe(true);
  });

  it('without main() leaves the attributes and matrix to the renderer', () => {
    const r = compile(d, { stage: 'vertex', vertexMain: false });
    expect(r.source).not.toMatch(/void main/);
    expect(r.source).not.toMatch(/a_position/);
    const own = `${r.source}in vec3 a_position;\nin vec3 a_normal;\nin vec2 a_uv;\nvoid main() { tg_position = a_position; tg_normal = a_normal; tg_uv = a_uv; gl_Position = vec4(a_position * (1.0 + tg_displacement()), 1.0); }\n`;
    expect(validateGlsl(own, 'vert').ok).toBe(true);
  });

  it('shares uniform names, types and bindings with the fragment stage', () => {
    const frag = compile(d);
    const vert = compile(d, { stage: 'vertex' });
    const byName = new Map(frag.uniforms.map((u) => [u.name, u]));
    const sharedNames = vert.uniforms.filter((u) => byName.has(u.name));
    expect(sharedNames.length).toBeGreaterThan(0);
    for (const u of sharedNames) expect(byName.get(u.name)).toEqual(u);
    // The displacement-only group's inner uniform is in the vertex stage only.
    expect(vert.uniforms.some((u) => u.group === 'G')).toBe(true);
    expect(frag.uniforms.some((u) => u.group === 'G')).toBe(false);
  });

  it('an unconnected displacement is its uniform', () => {
    const r = compile(doc([node('o', 'output/surface', { params: { displacement: 0.3 } })]), { stage: 'vertex' });
    expect(r.uniforms).toMatchObject([{ node: 'o', param: 'displacement', type: 'float', value: 0.3 }]);
    expect(r.source).toContain('return u_n0_displacement;');
  });
});
