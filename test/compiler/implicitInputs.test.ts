// Inputs with InputSpec.implicit: unconnected, they read the shader input (tg_position)
// converted to their type instead of a uniform, so a texture node on its own renders.
// A wire replaces it; parameters stored for it change neither the source nor the uniforms.
import { describe, expect, it } from 'vitest';
import { compile } from '../../src/compiler/compile';
import { libraryNodes } from '../../src/nodes/library';
import { definitionPorts } from '../../src/nodes/ports';
import { validateGlsl } from '../../src/node/glslang';
import { doc, edge, errorsOf, group, node } from './docs';

const alone = (type: string, extra = {}) =>
  doc([node('n', type, extra), node('o', 'output/surface')], [edge('n.out', 'o.color')]);

describe('implicit coordinate inputs', () => {
  it('every noise, fractal, pattern and coordinate node takes the texture position on p', () => {
    const defs = libraryNodes.filter((d) => ['noise', 'fractal', 'pattern', 'coord'].includes(d.category));
    expect(defs.length).toBeGreaterThan(20);
    for (const def of defs) {
      const p = definitionPorts(def).inputs.find((i) => i.name === 'p');
      expect(p?.spec.implicit, def.type).toBe('position');
    }
  });

  it('unconnected: the call reads tg_position and p has no uniform', () => {
    const r = compile(alone('noise/perlin3'));
    expect(errorsOf(r)).toEqual([]);
    expect(r.source).toMatch(/= perlin3\(tg_position\);/);
    expect(r.uniforms.map((u) => u.param)).not.toContain('p');
    expect(validateGlsl(r.source).ok).toBe(true);
  });

  it('converted to the input type by the conversion table (vec3 -> vec2 truncates)', () => {
    const r = compile(alone('noise/simplex2'));
    expect(r.source).toMatch(/= simplex2\(\(tg_position\)\.xy\);/);
    expect(validateGlsl(r.source).ok).toBe(true);
  });

  it('a wire replaces it', () => {
    const r = compile(
      doc(
        [node('s', 'coord/scale'), node('n', 'noise/perlin3'), node('o', 'output/surface')],
        [edge('s.out', 'n.p'), edge('n.out', 'o.color')],
      ),
    );
    expect(r.source).toMatch(/= scale_coords\(tg_position, /);
    expect(r.source).toMatch(/= perlin3\(n\d+_out\);/);
  });

  it('a stored value for it changes neither the source nor the uniforms (only structure does)', () => {
    const plain = compile(alone('pattern/bricks'));
    const valued = compile(alone('pattern/bricks', { params: { p: [5, 6, 7] } }));
    expect(valued.source).toBe(plain.source);
    expect(valued.uniforms).toEqual(plain.uniforms);
  });

  it('valid in the vertex stage (displacement) and inside a group function', () => {
    const G = group(
      'G',
      [],
      [{ name: 'y', type: 'float' }],
      [node('n', 'fractal/turbulence'), node('out', 'group/output')],
      [edge('n.out', 'out.y')],
    );
    const d = doc(
      [node('g', 'group', { group: 'G' }), node('o', 'output/surface')],
      [edge('g.y', 'o.displacement'), edge('g.y', 'o.color')],
      { G },
    );
    const fragment = compile(d);
    const vertex = compile(d, { stage: 'vertex' });
    expect(errorsOf(fragment)).toEqual([]);
    expect(errorsOf(vertex)).toEqual([]);
    expect(fragment.source).toMatch(/turbulence_perlin3\(tg_position, /);
    expect(validateGlsl(fragment.source).ok).toBe(true);
    expect(validateGlsl(vertex.source, 'vert').ok).toBe(true);
  });

  it('other unconnected inputs are still uniforms', () => {
    const r = compile(alone('pattern/checker'));
    expect(r.uniforms.map((u) => u.param)).toEqual(['scale']);
  });
});
