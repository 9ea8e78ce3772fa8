// Promoted parameters: an inner parameter promoted to its group becomes an argument of the
// group function and a uniform per instance; editing one instance's value changes no
// source; the instance's widget borrows the inner input's range; and the GPU computes
// each instance with its own value.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { compile } from '../../src/compiler/compile';
import { resolvePorts } from '../../src/compiler/resolvePorts';
import { uniformValues } from '../../src/compiler/uniformValues';
import { portResolver } from '../../src/compiler/resolvePorts';
import { promoteParamOps } from '../../src/graph/promoteParam';
import { applyTransaction } from '../../src/graph/transaction';
import type { GraphDocument } from '../../src/graph/types';
import { validateGlsl } from '../../src/node/glslang';
import { sampleGraph } from '../../src/node/sample';
import { closeSharedDevice } from '../../src/node/sharedDevice';
import { requireMesa } from '../support/requireTools';
import { codeNode, doc, edge, errorsOf, group, node } from './docs';

/** G(x) -> y = x * b (inner multiply, b = 0.25), used by g1 (x = 2) and g2 (x = 4); output g1 + g2. */
function base(): GraphDocument {
  const G = group(
    'G',
    [{ name: 'x', type: 'float', default: 1 }],
    [{ name: 'y', type: 'float' }],
    [node('in', 'group/input'), node('mul', 'math/multiply', { params: { b: 0.25 } }), node('out', 'group/output')],
    [edge('in.x', 'mul.a'), edge('mul.out', 'out.y')],
  );
  return doc(
    [
      node('g1', 'group', { group: 'G', params: { x: 2 } }),
      node('g2', 'group', { group: 'G', params: { x: 4 } }),
      codeNode('sum', 'float s(float a, float b) { return a + b; }'),
      node('o', 'output/surface'),
    ],
    [edge('g1.y', 'sum.a'), edge('g2.y', 'sum.b'), edge('sum.out', 'o.color')],
    { G },
  );
}

function promoted(): GraphDocument {
  const d = base();
  const plan = promoteParamOps(d, { group: 'G', node: 'mul', param: 'b', type: 'float', value: 0.25 });
  if ('error' in plan) throw new Error(plan.error);
  const r = applyTransaction(d, { ops: plan.ops }, { resolvePorts: portResolver });
  if (!r.ok) throw new Error(r.error.message);
  return r.doc;
}

const withParam = (d: GraphDocument, id: string, name: string, value: number): GraphDocument => ({
  ...d,
  nodes: d.nodes.map((n) => (n.id === id ? { ...n, params: { ...n.params, [name]: value } } : n)),
});

describe('promoted parameters', () => {
  it('become an argument of the group function and one uniform per instance, replacing the shared inner uniform', () => {
    const before = compile(base());
    expect(before.uniforms.filter((u) => u.group === 'G').map((u) => u.param)).toEqual(['b']);
    const r = compile(promoted());
    expect(errorsOf(r)).toEqual([]);
    expect(r.source).toContain('void g0(in float i0, in float i1, out float o0)');
    expect(r.uniforms.filter((u) => u.group === 'G')).toEqual([]);
    const perInstance = r.uniforms.filter((u) => u.param === 'b').map((u) => [u.node, u.value, u.group]);
    expect(perInstance.sort()).toEqual([
      ['g1', 0.25, undefined],
      ['g2', 0.25, undefined],
    ]);
    expect(validateGlsl(r.source).ok, r.source).toBe(true);
  });

  it('editing one instance’s value changes no source, only that instance’s uniform', () => {
    const d = promoted();
    const r = compile(d);
    const edited = withParam(d, 'g1', 'b', 3);
    const again = compile(edited);
    expect(again.source).toBe(r.source);
    const values = uniformValues(edited, r);
    const byNode = Object.fromEntries(values.filter((u) => u.param === 'b').map((u) => [u.node, u.value]));
    expect(byNode).toEqual({ g1: 3, g2: 0.25 });
  });

  it('the instance input borrows the inner input’s slider range but not its implicit position', () => {
    const d = promoted();
    const g1 = d.nodes.find((n) => n.id === 'g1')!;
    const ports = resolvePorts(g1, d, { kind: 'root' });
    if (!ports.ok) throw new Error('ports');
    const b = ports.ports.inputs.find((i) => i.name === 'b');
    expect(b?.spec).toMatchObject({ widget: 'slider', softMin: 0, softMax: 2 });
    // an input feeding a scale's p (implicit position) stays a plain input with its default
    const S = group(
      'S',
      [{ name: 'p', type: 'vec3' }],
      [{ name: 'q', type: 'vec3' }],
      [node('in', 'group/input'), node('sc', 'coord/scale'), node('out', 'group/output')],
      [edge('in.p', 'sc.p'), edge('sc.out', 'out.q')],
    );
    const s = doc([node('s', 'group', { group: 'S' })], [], { S });
    const sp = resolvePorts(s.nodes[0], s, { kind: 'root' });
    expect(sp.ok && sp.ports.inputs[0].spec.implicit).toBeUndefined();
    expect(sp.ok && sp.ports.inputs[0].spec.widget).toBe('vector');
  });
});

describe('promoted parameters on the GPU', () => {
  beforeAll(() => {
    requireMesa();
  });
  afterAll(() => closeSharedDevice());

  it('each instance computes with its own value', async () => {
    const d = withParam(withParam(promoted(), 'g1', 'b', 3), 'g2', 'b', 0.5);
    const [g1] = await sampleGraph(d, [[0, 0, 0]], { target: { kind: 'node', node: 'g1' } });
    const [g2] = await sampleGraph(d, [[0, 0, 0]], { target: { kind: 'node', node: 'g2' } });
    const [sum] = await sampleGraph(d, [[0, 0, 0]], { target: { kind: 'node', node: 'sum' } });
    expect(g1 as number).toBeCloseTo(2 * 3, 5);
    expect(g2 as number).toBeCloseTo(4 * 0.5, 5);
    expect(sum as number).toBeCloseTo(6 + 2, 5);
  });
});
