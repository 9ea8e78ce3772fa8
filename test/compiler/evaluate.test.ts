// Compiled graphs evaluated on the GPU (Mesa llvmpipe through the native renderer, read
// back as 32-bit floats) against values computed here in JavaScript: conversions, genType
// arithmetic, group functions, probes into groups, code-node outputs and uniform values.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { CompileTarget } from '../../src/compiler/types';
import type { GraphDocument } from '../../src/graph/types';
import { sampleGraph, type SampleValue } from '../../src/node/sample';
import { closeSharedDevice } from '../../src/node/sharedDevice';
import { requireMesa } from '../support/requireTools';
import { codeNode, doc, edge, group, node } from './docs';

const POINTS = [
  [0.1, 0.2, 0.3],
  [-1.5, 2.25, 4],
  [3, -0.5, 0.75],
];
const POS = node('p', 'input/position');

async function at(d: GraphDocument, target?: CompileTarget): Promise<SampleValue[]> {
  return sampleGraph(d, POINTS, target ? { target } : {});
}

function close(actual: SampleValue[], expected: (number | number[])[]): void {
  expect(actual).toHaveLength(expected.length);
  actual.forEach((a, i) => {
    const e = expected[i];
    if (typeof e === 'number') expect(a as number).toBeCloseTo(e, 5);
    else (a as number[]).forEach((x, c) => expect(x).toBeCloseTo(e[c], 5));
  });
}

describe('compiled graphs evaluate to the expected values', () => {
  beforeAll(() => {
    requireMesa();
  });
  afterAll(() => closeSharedDevice());

  it('genType add: vec3 position plus a float parameter splatted', async () => {
    const d = doc(
      [POS, node('a', 'math/add', { params: { b: 0.5 } }), node('o', 'output/surface')],
      [edge('p.out', 'a.a'), edge('a.out', 'o.color')],
    );
    close(
      await at(d),
      POINTS.map((p) => p.map((x) => x + 0.5)),
    );
  });

  it('conversions on wires: vec3 -> float averages, float -> vec2 splats, vec2 -> vec3 sets z = 0', async () => {
    const d = doc(
      [
        POS,
        codeNode('avg', 'float f(float v) { return v; }'),
        codeNode('spl', 'vec2 f(vec2 v) { return v; }'),
        codeNode('z0', 'vec3 f(vec3 v) { return v; }'),
      ],
      [edge('p.out', 'avg.v'), edge('avg.out', 'spl.v'), edge('spl.out', 'z0.v')],
    );
    const mean = POINTS.map(([x, y, z]) => (x + y + z) / 3);
    close(await at(d, { kind: 'node', node: 'avg' }), mean);
    close(
      await at(d, { kind: 'node', node: 'z0' }),
      mean.map((m) => [m, m, 0]),
    );
  });

  it('code node out parameters are outputs', async () => {
    const d = doc(
      [POS, codeNode('c', 'float f(vec3 q, out float m, out vec2 w) { m = q.x * q.y; w = q.zx; return q.z; }')],
      [edge('p.out', 'c.q')],
    );
    close(
      await at(d, { kind: 'node', node: 'c', port: 'm' }),
      POINTS.map(([x, y]) => x * y),
    );
    close(
      await at(d, { kind: 'node', node: 'c', port: 'w' }),
      POINTS.map(([x, , z]) => [z, x]),
    );
  });

  it('groups nested three deep, and a probe into the innermost one', async () => {
    const A = group(
      'A',
      [{ name: 'x', type: 'float' }],
      [{ name: 'y', type: 'float' }],
      [node('in', 'group/input'), node('add', 'math/add', { params: { b: 0.25 } }), node('out', 'group/output')],
      [edge('in.x', 'add.a'), edge('add.out', 'out.y')],
    );
    const wrap = (id: string, inner: string) =>
      group(
        id,
        [{ name: 'x', type: 'float' }],
        [{ name: 'y', type: 'float' }],
        [
          node('in', 'group/input'),
          node('inst', 'group', { group: inner }),
          node('times', 'code', { code: 'float f(float v) { return v * 2.0; }' }),
          node('out', 'group/output'),
        ],
        [edge('in.x', 'inst.x'), edge('inst.y', 'times.v'), edge('times.out', 'out.y')],
      );
    const d = doc(
      [
        POS,
        codeNode('x', 'float f(vec3 v) { return v.x; }'),
        node('top', 'group', { group: 'C' }),
        node('o', 'output/surface'),
      ],
      [edge('p.out', 'x.v'), edge('x.out', 'top.x'), edge('top.y', 'o.color')],
      { A, B: wrap('B', 'A'), C: wrap('C', 'B') },
    );
    close(
      await at(d),
      POINTS.map(([x]) => (x + 0.25) * 4),
    );
    close(
      await at(d, { kind: 'node', node: 'add', path: ['top', 'inst', 'inst'] }),
      POINTS.map(([x]) => x + 0.25),
    );
    close(
      await at(d, { kind: 'node', node: 'times', path: ['top', 'inst'] }),
      POINTS.map(([x]) => (x + 0.25) * 2),
    );
  });

  it('parameter values reach the shader (per-instance group inputs included)', async () => {
    const G = group(
      'G',
      [{ name: 'x', type: 'float', default: 10 }],
      [{ name: 'y', type: 'float' }],
      [node('in', 'group/input'), node('add', 'math/add', { params: { b: 1 } }), node('out', 'group/output')],
      [edge('in.x', 'add.a'), edge('add.out', 'out.y')],
    );
    const d = doc(
      [
        node('g1', 'group', { group: 'G', params: { x: 3 } }),
        node('g2', 'group', { group: 'G' }),
        codeNode('sum', 'float f(float a, float b) { return a * 100.0 + b; }'),
      ],
      [edge('g1.y', 'sum.a'), edge('g2.y', 'sum.b')],
      { G },
    );
    close(
      await at(d, { kind: 'node', node: 'sum' }),
      POINTS.map(() => 4 * 100 + 11),
    );
  });

  it('an unconnected coordinate input reads the texture position: the node alone equals it fed by Position', async () => {
    for (const type of [
      'noise/perlin3',
      'noise/perlin2',
      'fractal/fbm',
      'pattern/bricks',
      'pattern/radial_gradient',
      'coord/twist',
    ]) {
      const alone = await at(doc([node('n', type), node('o', 'output/surface')], [edge('n.out', 'o.color')]));
      const fed = await at(
        doc([POS, node('n', type), node('o', 'output/surface')], [edge('p.out', 'n.p'), edge('n.out', 'o.color')]),
      );
      close(alone, fed as (number | number[])[]);
      // varies with the point (a brick mask is 0 or 1, so only its equality is checked)
      if (type !== 'pattern/bricks')
        expect(new Set(alone.map((v) => JSON.stringify(v))).size, type).toBe(POINTS.length);
    }
  });

  it("a code node calling fbm gets the fractal/fbm node's default basis", async () => {
    const call = codeNode('c', 'float f(vec3 q) { return fbm(q, 0.0, 5.0, 2.0, 0.5, vec3(0.0), false); }');
    const viaCode = await at(
      doc([POS, call, node('o', 'output/surface')], [edge('p.out', 'c.q'), edge('c.out', 'o.color')]),
    );
    const viaNode = await at(
      doc(
        [POS, node('n', 'fractal/fbm', { params: { octaves: 5, filtered: false } }), node('o', 'output/surface')],
        [edge('p.out', 'n.p'), edge('n.out', 'o.color')],
      ),
    );
    close(viaCode, viaNode as number[]);
  });
});
