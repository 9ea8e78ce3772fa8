import { describe, expect, it } from 'vitest';
import type { Edge, NodeInstance } from '../../src/graph/types';
import { componentLabels, portMeaning } from '../../src/editor/componentLabels';

const node = (id: string, type: string, label?: string): NodeInstance => ({
  id,
  type,
  position: [0, 0],
  params: {},
  ...(label ? { label } : {}),
});
const edge = (from: string, to: string, port = 'a', fromPort = 'out'): Edge => ({
  id: `${from}-${to}-${port}`,
  from: { node: from, port: fromPort },
  to: { node: to, port },
});

describe('hover readout component labels', () => {
  const graph = {
    nodes: [
      node('pos', 'input/position'),
      node('nrm', 'input/normal'),
      node('uv', 'input/uv'),
      node('col', 'input/color'),
      node('ramp', 'color/ramp'),
      node('warp', 'coord/domain_warp'),
      node('noise', 'noise/perlin3'),
      node('offset', 'math/add'),
      node('tinted', 'math/multiply'),
      node('lonely', 'math/add'),
      node('chain', 'math/abs'),
      node('c1', 'code'),
      node('c2', 'code', 'Base colour'),
      node('uvs', 'math/multiply'),
    ],
    edges: [
      edge('pos', 'offset'),
      edge('ramp', 'tinted', 'b'),
      edge('noise', 'tinted', 'a'),
      edge('offset', 'chain', 'x'),
      edge('uv', 'uvs'),
    ],
  };
  it('positions, normals and coordinate nodes are vectors; colours and ramps are colours', () => {
    expect(portMeaning(graph, 'pos')).toBe('vector');
    expect(portMeaning(graph, 'nrm')).toBe('vector');
    expect(portMeaning(graph, 'warp')).toBe('vector');
    expect(portMeaning(graph, 'uv')).toBe('uv');
    expect(portMeaning(graph, 'col')).toBe('color');
    expect(portMeaning(graph, 'ramp')).toBe('color');
  });
  it('generic math takes the meaning of what flows in, through chains', () => {
    expect(portMeaning(graph, 'offset')).toBe('vector');
    expect(portMeaning(graph, 'chain')).toBe('vector');
    // a scalar noise says nothing; the ramp on the other input makes the product a colour
    expect(portMeaning(graph, 'tinted')).toBe('color');
    expect(portMeaning(graph, 'uvs')).toBe('uv');
    expect(portMeaning(graph, 'lonely')).toBeNull();
    expect(portMeaning(graph, 'noise')).toBeNull();
  });
  it('code nodes say what they hold by label or port name only', () => {
    expect(portMeaning(graph, 'c1')).toBeNull();
    expect(portMeaning(graph, 'c2')).toBe('color');
    expect(portMeaning(graph, 'c1', 'baseColor')).toBe('color');
    expect(portMeaning(graph, 'missing')).toBeNull();
  });
  it('a cycle through math nodes ends', () => {
    const cyc = { nodes: [node('a', 'math/add'), node('b', 'math/add')], edges: [edge('a', 'b'), edge('b', 'a')] };
    expect(portMeaning(cyc, 'a')).toBeNull();
  });
  it('labels by meaning and component count', () => {
    expect(componentLabels('vector', 3)).toEqual(['x', 'y', 'z']);
    expect(componentLabels('color', 4)).toEqual(['r', 'g', 'b', 'a']);
    expect(componentLabels('uv', 2)).toEqual(['u', 'v']);
    expect(componentLabels(null, 2)).toEqual(['x', 'y']);
    expect(componentLabels(null, 3)).toEqual(['r', 'g', 'b']);
    expect(componentLabels('vector', 1)).toEqual(['']);
  });
});
