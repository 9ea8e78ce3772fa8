import { describe, expect, it } from 'vitest';
import { parseDocument, type ParseResult } from '../../src/graph/parseDocument';
import type { Diagnostic } from '../../src/graph/diagnostic';
import type { GraphDocument, GroupDefinition } from '../../src/graph/types';
import { fakeResolver } from './fakeResolver';
import { doc, edge, node, noiseGraph } from './builders';

const parse = (input: unknown) => parseDocument(input, { resolvePorts: fakeResolver });
const errors = (r: ParseResult) => r.diagnostics.filter((d) => d.severity === 'error');
const warnings = (r: ParseResult) => r.diagnostics.filter((d) => d.severity === 'warning');
const withCode = (r: ParseResult, code: string): Diagnostic[] => r.diagnostics.filter((d) => d.code === code);

/** A group definition with an input and an output wired straight through an add node. */
function passGroup(id: string, extraNodes: GroupDefinition['nodes'] = []): GroupDefinition {
  return {
    id,
    name: id,
    inputs: [{ name: 'a', type: 'float' }],
    outputs: [{ name: 'out', type: 'float' }],
    nodes: [node('in', 'group/input'), node('add', 'math/add'), node('out', 'group/output'), ...extraNodes],
    edges: [edge('g1', 'in', 'a', 'add', 'a'), edge('g2', 'add', 'out', 'out', 'out')],
  };
}

describe('parseDocument: valid documents', () => {
  it('accepts a valid document from JSON text and returns an equal plain copy', () => {
    const source = noiseGraph();
    const r = parse(JSON.stringify(source));
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.doc).toEqual(source);
    expect(r.diagnostics).toEqual([]);
  });

  it('accepts an already parsed value without keeping references to it', () => {
    const source = noiseGraph();
    const r = parse(source);
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.doc).toEqual(source);
    expect(r.doc.nodes[1]).not.toBe(source.nodes[1]);
    expect(r.doc.nodes[1].params).not.toBe(source.nodes[1].params);
  });

  it('fills in optional lists: missing edges, groups and params', () => {
    const r = parse({ format: 'texgraph/1', nodes: [{ id: 'out', type: 'output/surface', position: [1, 2] }] });
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.doc).toEqual({
      format: 'texgraph/1',
      nodes: [{ id: 'out', type: 'output/surface', position: [1, 2], params: {} }],
      edges: [],
      groups: {},
    });
  });

  it('accepts a document with a group whose ports resolve through its interface', () => {
    const d: GraphDocument = doc(
      [node('v', 'input/value'), node('g', 'group', { group: 'pass' }), node('out', 'output/surface')],
      [edge('e1', 'v', 'out', 'g', 'a'), edge('e2', 'g', 'out', 'out', 'displacement')],
      { pass: passGroup('pass') },
    );
    const r = parse(d);
    expect(r.diagnostics).toEqual([]);
    expect(r.ok).toBe(true);
  });

  it('runs no port checks without a resolver', () => {
    const r = parseDocument(doc([node('x', 'no/such-type'), node('out', 'output/surface')]));
    expect(r.ok).toBe(true);
  });
});

describe('parseDocument: JSON and structure', () => {
  it('reports truncated JSON text with its position', () => {
    const text = JSON.stringify(noiseGraph(), null, 2);
    const cut = text.slice(0, text.indexOf('"edges"') + 12);
    const r = parse(cut);
    expect(r.ok).toBe(false);
    const [d] = errors(r);
    expect(d.code).toBe('json-syntax');
    const lines = cut.split('\n');
    expect(d.line).toBe(lines.length);
    expect(d.message).toContain(`line ${lines.length}, column ${lines[lines.length - 1].length + 1}`);
    expect(d.message).toContain('truncated');
  });

  it('reports a syntax error in the middle with line and column', () => {
    const r = parse('{\n  "format": "texgraph/1",\n  "nodes": [1 2]\n}');
    const [d] = errors(r);
    expect(d.code).toBe('json-syntax');
    expect(d.message).toContain('line 3, column 15');
    expect(d.message).toContain("expected ',' or ']'");
  });

  it('rejects JSON that is not an object', () => {
    for (const value of ['42', '"texgraph/1"', '[]', 'null', 'true']) {
      const r = parse(value);
      expect(r.ok).toBe(false);
      expect(errors(r)[0].code).toBe('not-a-document');
      expect(errors(r)[0].message).toMatch(/^document: expected a texgraph document/);
    }
  });

  it('names the path and the received value of a wrong type', () => {
    const d = noiseGraph();
    const bad = { ...d, nodes: d.nodes.map((n, i) => (i === 1 ? { ...n, position: [0, 'abc'] } : n)) };
    const r = parse(bad);
    expect(r.ok).toBe(false);
    expect(errors(r)).toEqual([
      expect.objectContaining({
        code: 'schema',
        jsonPath: ['nodes', 1, 'position', 1],
        message: 'nodes[1].position[1]: expected a number, got "abc"',
      }),
    ]);
  });

  it('reports every structural problem at once, not just the first', () => {
    const r = parse({
      format: 'texgraph/1',
      nodes: [
        { id: 'a', position: [0, 0] },
        { id: 3, type: 'x', position: [0] },
      ],
      edges: [{ id: 'e', from: { node: 'a' }, to: {} }],
    });
    const paths = errors(r).map((d) => d.jsonPath);
    expect(paths).toEqual(
      expect.arrayContaining([
        ['nodes', 0, 'type'],
        ['nodes', 1, 'id'],
        ['nodes', 1, 'position', 1],
        ['edges', 0, 'from', 'port'],
        ['edges', 0, 'to', 'node'],
        ['edges', 0, 'to', 'port'],
      ]),
    );
    expect(errors(r).find((d) => d.jsonPath?.join() === 'nodes,0,type')?.message).toBe(
      'nodes[0].type: missing required property "type": expected a node type such as "noise/perlin3"',
    );
  });

  it('rejects NaN, Infinity and numbers too big for a double', () => {
    const r = parse('{"format":"texgraph/1","nodes":[{"id":"a","type":"output/surface","position":[1e400,0]}]}');
    expect(errors(r)[0].message).toBe('nodes[0].position[0]: expected a finite number, got Infinity');
    const r2 = parse({ format: 'texgraph/1', nodes: [{ id: 'a', type: 'output/surface', position: [0, NaN] }] });
    expect(errors(r2)[0].message).toBe('nodes[0].position[1]: expected a number, got NaN');
  });

  it('checks colour ramps field by field, including the 16-stop limit', () => {
    const stops = Array.from({ length: 17 }, (_, i) => ({ pos: i / 16, color: [0, 0, 0, 1] }));
    const d = noiseGraph();
    const bad = {
      ...d,
      nodes: d.nodes.map((n) => (n.id === 'ramp' ? { ...n, params: { ramp: { interpolation: 'cubic', stops } } } : n)),
    };
    const r = parse(bad);
    const messages = errors(r).map((e) => e.message);
    expect(messages).toContain(
      'nodes[2].params.ramp.interpolation: expected "linear", "constant" or "smooth", got "cubic"',
    );
    expect(messages).toContain('nodes[2].params.ramp.stops: a colour ramp holds at most 16 stops, got an array of 17');
  });

  it('warns about unknown properties and drops them', () => {
    const d = noiseGraph();
    const r = parse({ ...d, author: 'me', nodes: d.nodes.map((n, i) => (i === 0 ? { ...n, colour: '#ff0000' } : n)) });
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(warnings(r).map((w) => w.jsonPath)).toEqual(expect.arrayContaining([['author'], ['nodes', 0, 'colour']]));
    expect(warnings(r)).toHaveLength(2);
    expect(warnings(r).find((w) => w.jsonPath?.[0] === 'author')?.message).toBe(
      'author: unknown property, ignored: check its spelling',
    );
    expect(r.doc).toEqual(d);
  });

  it('rejects __proto__ keys without polluting any prototype', () => {
    const text =
      '{"format":"texgraph/1","nodes":[{"id":"a","type":"output/surface","position":[0,0],"params":{"__proto__":{"polluted":true}}}],"__proto__":{"polluted":true}}';
    const r = parse(text);
    expect(r.ok).toBe(false);
    expect(withCode(r, 'reserved-key').map((d) => d.jsonPath)).toEqual([
      ['__proto__'],
      ['nodes', 0, 'params', '__proto__'],
    ]);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
    expect(Object.prototype).not.toHaveProperty('polluted');
  });

  it('rejects a group id that is a reserved name instead of dropping it silently', () => {
    const r = parse({
      ...doc([node('out', 'output/surface')]),
      groups: JSON.parse('{"constructor": {"id": "constructor", "name": "x", "nodes": []}}'),
    });
    expect(withCode(r, 'reserved-key').map((d) => d.jsonPath)).toEqual([['groups', 'constructor']]);
  });
});

describe('parseDocument: semantic checks', () => {
  it('duplicate node ids', () => {
    const d = noiseGraph();
    const r = parse({ ...d, nodes: [...d.nodes, node('noise', 'input/value')] });
    expect(errors(r)).toEqual([
      expect.objectContaining({ code: 'duplicate-node-id', jsonPath: ['nodes', 4, 'id'], node: 'noise' }),
    ]);
    expect(errors(r)[0].message).toContain('already used by nodes[1]');
  });

  it('duplicate edge ids', () => {
    const d = noiseGraph();
    const r = parse({
      ...d,
      nodes: [...d.nodes, node('v', 'input/value')],
      edges: [...d.edges, edge('e1', 'v', 'out', 'out', 'displacement')],
    });
    expect(errors(r)).toEqual([expect.objectContaining({ code: 'duplicate-edge-id', jsonPath: ['edges', 3, 'id'] })]);
  });

  it('ids that do not match ID_PATTERN', () => {
    const r = parse(
      doc(
        [node('has space', 'input/value'), node('out', 'output/surface')],
        [edge('e/1', 'has space', 'out', 'out', 'displacement')],
      ),
    );
    expect(errors(r).map((e) => [e.code, e.jsonPath])).toEqual([
      ['invalid-id', ['nodes', 0, 'id']],
      ['invalid-id', ['edges', 0, 'id']],
    ]);
    expect(errors(r)[0].message).toBe(
      'nodes[0].id: node id "has space" is not valid: use 1 to 64 letters, digits, "_" or "-"',
    );
  });

  it('edges referring to missing nodes', () => {
    const d = noiseGraph();
    const r = parse({
      ...d,
      edges: [
        ...d.edges,
        edge('e9', 'ghost', 'out', 'out', 'displacement'),
        edge('e10', 'noise', 'out', 'nowhere', 'x'),
      ],
    });
    expect(errors(r).map((e) => e.jsonPath)).toEqual([
      ['edges', 3, 'from', 'node'],
      ['edges', 4, 'to', 'node'],
    ]);
    expect(errors(r)[0].message).toBe(
      'edges[3].from.node: edge "e9" starts at node "ghost", which does not exist in the root graph: fix the id or remove the edge',
    );
  });

  it('an input with more than one incoming edge', () => {
    const d = noiseGraph();
    const r = parse({
      ...d,
      nodes: [...d.nodes, node('v', 'input/value')],
      edges: [...d.edges, edge('e4', 'v', 'out', 'ramp', 't')],
    });
    expect(errors(r)).toEqual([
      expect.objectContaining({ code: 'multiple-inputs', jsonPath: ['edges', 3], node: 'ramp', port: 't' }),
    ]);
    expect(errors(r)[0].message).toContain('already has an incoming edge ("e2", edges[1])');
  });

  it('edges from a missing output port and into a missing input port', () => {
    const d = noiseGraph();
    const r = parse({
      ...d,
      edges: [edge('e1', 'pos', 'uv', 'noise', 'p'), edge('e2', 'noise', 'out', 'ramp', 'offset'), d.edges[2]],
    });
    expect(errors(r).map((e) => [e.code, e.jsonPath])).toEqual([
      ['missing-port', ['edges', 0, 'from', 'port']],
      ['missing-port', ['edges', 1, 'to', 'port']],
    ]);
    expect(errors(r)[0].message).toContain('has no such output (outputs: out)');
    expect(errors(r)[1].message).toContain('has no such input (inputs: t)');
  });

  it('an edge into a parameter that cannot take a wire', () => {
    const d = noiseGraph();
    const r = parse({
      ...d,
      nodes: [...d.nodes, node('v', 'input/value')],
      edges: [...d.edges, edge('e4', 'v', 'out', 'ramp', 'ramp')],
    });
    expect(errors(r)).toEqual([
      expect.objectContaining({ code: 'not-connectable', jsonPath: ['edges', 3, 'to', 'port'] }),
    ]);
  });

  it('type mismatches that no conversion covers', () => {
    const r = parse(
      doc(
        [node('pos', 'input/position'), node('sel', 'math/select'), node('out', 'output/surface')],
        [edge('e1', 'pos', 'out', 'sel', 'index'), edge('e2', 'sel', 'out', 'out', 'displacement')],
      ),
    );
    expect(errors(r)).toEqual([expect.objectContaining({ code: 'type-mismatch', jsonPath: ['edges', 0] })]);
    expect(errors(r)[0].message).toContain('no conversion turns vec3 into int');
  });

  it('conversions from the table are allowed (vec3 -> float, float -> vec4, genType either way)', () => {
    const r = parse(
      doc(
        [
          node('pos', 'input/position'),
          node('add', 'math/add'),
          node('ramp', 'color/ramp'),
          node('out', 'output/surface'),
        ],
        [
          edge('e1', 'pos', 'out', 'add', 'a'),
          edge('e2', 'add', 'out', 'ramp', 't'),
          edge('e3', 'pos', 'out', 'out', 'color'),
          edge('e4', 'add', 'out', 'out', 'displacement'),
        ],
      ),
    );
    expect(r.diagnostics).toEqual([]);
  });

  it('cycles, naming the node ids in order', () => {
    const r = parse(
      doc(
        [node('a', 'math/add'), node('b', 'math/add'), node('c', 'math/add'), node('out', 'output/surface')],
        [
          edge('ab', 'a', 'out', 'b', 'a'),
          edge('bc', 'b', 'out', 'c', 'a'),
          edge('ca', 'c', 'out', 'a', 'a'),
          edge('co', 'c', 'out', 'out', 'displacement'),
        ],
      ),
    );
    expect(errors(r)).toEqual([expect.objectContaining({ code: 'cycle', node: 'a', jsonPath: ['edges', 2] })]);
    expect(errors(r)[0].message).toContain('a -> b -> c -> a');
    expect(errors(r)[0].message).toContain('"ab", "bc", "ca"');
  });

  it('a node wired to itself is a cycle', () => {
    const r = parse(doc([node('a', 'math/add'), node('out', 'output/surface')], [edge('aa', 'a', 'out', 'a', 'b')]));
    expect(errors(r)[0].message).toContain('a -> a');
  });

  it('group instances referring to a missing group definition', () => {
    const r = parse(doc([node('g', 'group', { group: 'nope' }), node('h', 'group'), node('out', 'output/surface')]));
    expect(errors(r).map((e) => [e.code, e.jsonPath])).toEqual([
      ['missing-group', ['nodes', 0, 'group']],
      ['missing-group', ['nodes', 1]],
    ]);
    expect(errors(r)[0].message).toContain('refers to group definition "nope", which does not exist');
  });

  it('a group that contains itself directly', () => {
    const self = passGroup('loop', [node('again', 'group', { group: 'loop' })]);
    const r = parse(doc([node('out', 'output/surface')], [], { loop: self }));
    expect(withCode(r, 'recursive-group')).toEqual([
      expect.objectContaining({ jsonPath: ['groups', 'loop', 'nodes', 3, 'group'] }),
    ]);
    expect(withCode(r, 'recursive-group')[0].message).toContain('loop -> loop');
  });

  it('groups that contain themselves through nesting', () => {
    const a = passGroup('a', [node('toB', 'group', { group: 'b' })]);
    const b = passGroup('b', [node('toC', 'group', { group: 'c' })]);
    const c = passGroup('c', [node('toA', 'group', { group: 'a' })]);
    const r = parse(doc([node('out', 'output/surface')], [], { a, b, c }));
    const found = withCode(r, 'recursive-group');
    expect(found).toHaveLength(1);
    expect(found[0].message).toContain('a -> b -> c -> a');
    expect(found[0].jsonPath).toEqual(['groups', 'c', 'nodes', 3, 'group']);
  });

  it('warns when the root graph has no output/surface node', () => {
    const r = parse(doc([node('v', 'input/value')]));
    expect(r.ok).toBe(true);
    expect(warnings(r)).toEqual([expect.objectContaining({ code: 'no-output', jsonPath: ['nodes'] })]);
  });

  it('rejects several output/surface nodes', () => {
    const r = parse(doc([node('o1', 'output/surface'), node('o2', 'output/surface'), node('o3', 'output/surface')]));
    expect(errors(r).map((e) => [e.code, e.jsonPath])).toEqual([
      ['multiple-outputs', ['nodes', 1]],
      ['multiple-outputs', ['nodes', 2]],
    ]);
    expect(errors(r)[0].message).toContain('(o1, o2, o3)');
  });

  it('group/input and group/output nodes outside groups', () => {
    const r = parse(doc([node('i', 'group/input'), node('o', 'group/output'), node('out', 'output/surface')]));
    expect(errors(r).map((e) => [e.code, e.jsonPath])).toEqual([
      ['group-io-outside-group', ['nodes', 0, 'type']],
      ['group-io-outside-group', ['nodes', 1, 'type']],
    ]);
  });

  it('more than one group/input or group/output node in a group', () => {
    const g = passGroup('g', [node('in2', 'group/input'), node('out2', 'group/output')]);
    const r = parse(doc([node('out', 'output/surface')], [], { g }));
    expect(errors(r).map((e) => [e.code, e.jsonPath])).toEqual([
      ['duplicate-group-io', ['groups', 'g', 'nodes', 3]],
      ['duplicate-group-io', ['groups', 'g', 'nodes', 4]],
    ]);
  });

  it('unknown node types, naming the type and the node id', () => {
    const r = parse(doc([node('n7', 'noise/perlin9'), node('out', 'output/surface')]));
    expect(errors(r)).toEqual([
      expect.objectContaining({ code: 'unknown-node-type', jsonPath: ['nodes', 0, 'type'], node: 'n7' }),
    ]);
    expect(errors(r)[0].message).toContain('node "n7" has unknown type "noise/perlin9"');
  });

  it("a resolver's error (e.g. a code node without a function)", () => {
    const r = parse(doc([node('c', 'code', { code: 'oops' }), node('out', 'output/surface')]));
    expect(errors(r)).toEqual([expect.objectContaining({ code: 'node-ports', jsonPath: ['nodes', 0], node: 'c' })]);
    expect(errors(r)[0].message).toContain('defines no function');
  });

  it('checks parameter values against the input types', () => {
    const d = noiseGraph();
    const bad = {
      ...d,
      nodes: d.nodes.map((n) => (n.id === 'noise' ? { ...n, params: { scale: 'abc', p: [1, 2], octaves: 3 } } : n)),
    };
    const r = parse(bad);
    expect(errors(r).map((e) => e.message)).toEqual([
      'nodes[1].params.scale: expected a number, got "abc" (input "scale" of node "noise" is float)',
      'nodes[1].params.p: expected 3 numbers [x, y, z], got an array of 2 (input "p" of node "noise" is vec3)',
    ]);
    expect(warnings(r).map((w) => w.jsonPath)).toEqual([['nodes', 1, 'params', 'octaves']]);
  });

  it('runs the checks inside group definitions with group-relative paths', () => {
    const g = passGroup('g');
    const broken: GroupDefinition = {
      ...g,
      edges: [...g.edges, edge('g3', 'missing', 'out', 'add', 'b'), edge('g1', 'in', 'a', 'add', 'b')],
    };
    const r = parse(doc([node('out', 'output/surface')], [], { g: broken }));
    expect(errors(r).map((e) => [e.code, e.jsonPath])).toEqual([
      ['missing-node', ['groups', 'g', 'edges', 2, 'from', 'node']],
      ['duplicate-edge-id', ['groups', 'g', 'edges', 3, 'id']],
      ['multiple-inputs', ['groups', 'g', 'edges', 3]],
    ]);
    expect(errors(r)[0].message).toContain('in group "g"');
  });

  it('a group definition whose id differs from its key, and duplicate interface ports', () => {
    const g: GroupDefinition = {
      ...passGroup('other'),
      inputs: [
        { name: 'a', type: 'float' },
        { name: 'a', type: 'vec3' },
      ],
    };
    const r = parse(doc([node('out', 'output/surface')], [], { g }));
    expect(errors(r).map((e) => [e.code, e.jsonPath])).toEqual([
      ['group-id-mismatch', ['groups', 'g', 'id']],
      ['duplicate-interface-port', ['groups', 'g', 'inputs', 1, 'name']],
    ]);
  });

  it('warns about an output/surface node inside a group', () => {
    const r = parse(doc([node('out', 'output/surface')], [], { g: passGroup('g', [node('o', 'output/surface')]) }));
    expect(r.ok).toBe(true);
    expect(warnings(r).map((w) => w.code)).toEqual(['output-in-group']);
  });

  it('survives a resolver that throws', () => {
    const r = parseDocument(noiseGraph(), {
      resolvePorts: () => {
        throw new Error('boom');
      },
    });
    expect(r.ok).toBe(false);
    expect(errors(r).every((e) => e.code === 'node-ports' && e.message.includes('boom'))).toBe(true);
  });

  it('never throws on inputs that throw when read', () => {
    const hostile = new Proxy(
      {},
      {
        get: () => {
          throw new Error('no access');
        },
        ownKeys: () => {
          throw new Error('no keys');
        },
      },
    );
    const r = parse(hostile);
    expect(r.ok).toBe(false);
    expect(r.diagnostics[0].message).toMatch(/could not be read: no (access|keys)/);
  });
});
