// parseGraph: the graph layer's parseDocument with the compiler's port resolver.
import { describe, expect, it } from 'vitest';
import { parseGraph } from '../../src/compiler/parseGraph';
import { portResolver } from '../../src/compiler/resolvePorts';
import { codeNode, doc, edge, node } from './docs';

describe('parseGraph', () => {
  it('opens a valid document with library and code nodes', () => {
    const d = doc(
      [codeNode('c', 'vec3 f(float t) { return vec3(t); }'), node('a', 'math/add'), node('o', 'output/surface')],
      [edge('c.out', 'a.a'), edge('a.out', 'o.color')],
    );
    const r = parseGraph(JSON.stringify(d));
    expect(r.diagnostics.filter((x) => x.severity === 'error')).toEqual([]);
    expect(r.ok).toBe(true);
  });

  it('reports an edge to a port the code node does not have', () => {
    const d = doc([codeNode('c', 'float f(float t) { return t; }'), node('a', 'math/add')], [edge('a.out', 'c.nope')]);
    const r = parseGraph(d);
    expect(r.diagnostics.some((x) => x.severity === 'error' && JSON.stringify(x).includes('nope'))).toBe(true);
  });

  it('the resolver gives ports, an error for unparsable code, undefined for unknown types', () => {
    const d = doc([]);
    expect(
      portResolver(codeNode('c', 'float f(vec2 uv, out float m) { m = 1.0; return uv.x; }'), { kind: 'root' }, d),
    ).toEqual({
      inputs: [{ name: 'uv', type: 'vec2', connectable: true }],
      outputs: [
        { name: 'out', type: 'float' },
        { name: 'm', type: 'float' },
      ],
    });
    expect(portResolver(codeNode('c', 'float f( {'), { kind: 'root' }, d)).toHaveProperty('error');
    expect(portResolver(node('x', 'no/such'), { kind: 'root' }, d)).toBeUndefined();
  });
});
