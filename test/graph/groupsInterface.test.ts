import { describe, expect, it } from 'vitest';
import { applyOperation } from '../../src/graph/applyOperation';
import { applyTransaction } from '../../src/graph/transaction';
import { parseDocument } from '../../src/graph/parseDocument';
import type { Operation } from '../../src/graph/operation';
import type { GraphDocument, GroupDefinition } from '../../src/graph/types';
import { groupScope, ROOT } from '../../src/graph/scopeGraph';
import { promoteParamOps } from '../../src/graph/promoteParam';
import { fakeResolver } from './fakeResolver';
import { context, run, undo } from './applyWithFakePorts';
import { doc, edge, node } from './builders';

/** "noisy": p, scale -> perlin -> out (t); used twice in the root and once inside "outer". */
function noisy(): GroupDefinition {
  return {
    id: 'noisy',
    name: 'Noisy',
    inputs: [
      { name: 'p', type: 'vec3' },
      { name: 'scale', type: 'float', default: 2 },
    ],
    outputs: [
      { name: 't', type: 'float' },
      { name: 'u', type: 'float' },
    ],
    nodes: [
      node('in', 'group/input'),
      node('noise', 'noise/perlin3'),
      node('out', 'group/output', { params: { u: 0.5 } }),
    ],
    edges: [
      edge('i1', 'in', 'p', 'noise', 'p'),
      edge('i2', 'in', 'scale', 'noise', 'scale'),
      edge('i3', 'noise', 'out', 'out', 't'),
    ],
  };
}

function fixture(): GraphDocument {
  const outer: GroupDefinition = {
    id: 'outer',
    name: 'Outer',
    inputs: [{ name: 'p', type: 'vec3' }],
    outputs: [{ name: 'v', type: 'float' }],
    nodes: [
      node('in', 'group/input'),
      node('inner', 'group', { group: 'noisy', params: { scale: 7 } }),
      node('out', 'group/output'),
    ],
    edges: [edge('o1', 'in', 'p', 'inner', 'p'), edge('o2', 'inner', 't', 'out', 'v')],
  };
  return doc(
    [
      node('pos', 'input/position'),
      node('a', 'group', { group: 'noisy', params: { scale: 3 } }),
      node('b', 'group', { group: 'noisy' }),
      node('c', 'group', { group: 'outer' }),
      node('ramp', 'color/ramp'),
      node('b2', 'code', { code: 'float f(float x) { return x; }' }),
      node('out', 'output/surface'),
    ],
    [
      edge('e1', 'pos', 'out', 'a', 'p'),
      edge('e2', 'a', 't', 'ramp', 't'),
      edge('e3', 'pos', 'out', 'b', 'p'),
      edge('e4', 'b', 't', 'b2', 'x'),
      edge('e5', 'ramp', 'out', 'out', 'color'),
      edge('e6', 'pos', 'out', 'c', 'p'),
    ],
    { noisy: noisy(), outer },
  );
}

describe('renameInterfacePort', () => {
  it('renames an input in the definition, its inner wires, every instance wire and every instance value', () => {
    const d = fixture();
    const { doc: r } = run(d, {
      kind: 'renameInterfacePort',
      group: 'noisy',
      side: 'input',
      name: 'scale',
      to: 'frequency',
    });
    const g = r.groups.noisy;
    expect(g.inputs.map((p) => p.name)).toEqual(['p', 'frequency']);
    expect(g.inputs[1].default).toBe(2);
    expect(g.edges.find((e) => e.id === 'i2')?.from).toEqual({ node: 'in', port: 'frequency' });
    expect(r.nodes.find((n) => n.id === 'a')?.params).toEqual({ frequency: 3 });
    expect(r.groups.outer.nodes.find((n) => n.id === 'inner')?.params).toEqual({ frequency: 7 });
    // untouched things stay the same objects
    expect(r.nodes.find((n) => n.id === 'b')).toBe(d.nodes.find((n) => n.id === 'b'));
    expect(r.edges.find((e) => e.id === 'e1')).toBe(d.edges.find((e) => e.id === 'e1'));
  });

  it('renames an output: inner wire into group/output, its value there, and the wires leaving instances', () => {
    const d = fixture();
    const { doc: r } = run(d, { kind: 'renameInterfacePort', group: 'noisy', side: 'output', name: 't', to: 'turb' });
    expect(r.groups.noisy.outputs.map((p) => p.name)).toEqual(['turb', 'u']);
    expect(r.groups.noisy.edges.find((e) => e.id === 'i3')?.to).toEqual({ node: 'out', port: 'turb' });
    expect(r.edges.find((e) => e.id === 'e2')?.from).toEqual({ node: 'a', port: 'turb' });
    expect(r.edges.find((e) => e.id === 'e4')?.from).toEqual({ node: 'b', port: 'turb' });
    expect(r.groups.outer.edges.find((e) => e.id === 'o2')?.from).toEqual({ node: 'inner', port: 'turb' });
    const { doc: r2 } = run(r, { kind: 'renameInterfacePort', group: 'noisy', side: 'output', name: 'u', to: 'w' });
    expect(r2.groups.noisy.nodes.find((n) => n.id === 'out')?.params).toEqual({ w: 0.5 });
  });

  it('its inverse restores the document exactly', () => {
    const d = fixture();
    for (const op of [
      { kind: 'renameInterfacePort', group: 'noisy', side: 'input', name: 'scale', to: 'f' },
      { kind: 'renameInterfacePort', group: 'noisy', side: 'output', name: 't', to: 'x' },
      { kind: 'renameInterfacePort', group: 'noisy', side: 'output', name: 'u', to: 'x' },
    ] as const) {
      const { doc: r, inverse } = run(d, op);
      expect(undo(r, inverse)).toEqual(d);
    }
  });

  it('refuses names that are taken, empty or reserved, and ports that do not exist', () => {
    const d = fixture();
    const fail = (op: Operation) => {
      const r = applyOperation(d, op);
      expect(r.ok).toBe(false);
      return r.ok ? '' : r.error.message;
    };
    expect(fail({ kind: 'renameInterfacePort', group: 'noisy', side: 'input', name: 'scale', to: 'p' })).toMatch(
      /already has an input "p"/,
    );
    expect(fail({ kind: 'renameInterfacePort', group: 'noisy', side: 'input', name: 'scale', to: '  ' })).toMatch(
      /non-empty/,
    );
    expect(
      fail({ kind: 'renameInterfacePort', group: 'noisy', side: 'input', name: 'scale', to: '__proto__' }),
    ).toMatch(/reserved/);
    expect(fail({ kind: 'renameInterfacePort', group: 'noisy', side: 'input', name: 'nope', to: 'x' })).toMatch(
      /no input "nope".*"p", "scale"/,
    );
    expect(fail({ kind: 'renameInterfacePort', group: 'none', side: 'input', name: 'p', to: 'x' })).toMatch(
      /does not exist/,
    );
    // an input and an output may share a name
    expect(
      applyOperation(d, { kind: 'renameInterfacePort', group: 'noisy', side: 'output', name: 'u', to: 'p' }).ok,
    ).toBe(true);
  });
});

describe('removeInterfacePort', () => {
  it('removes the port, its inner wires, the wires at every instance and the instances’ values', () => {
    const d = fixture();
    const { doc: r } = run(d, { kind: 'removeInterfacePort', group: 'noisy', side: 'input', name: 'scale' });
    expect(r.groups.noisy.inputs.map((p) => p.name)).toEqual(['p']);
    expect(r.groups.noisy.edges.map((e) => e.id)).toEqual(['i1', 'i3']);
    expect(r.nodes.find((n) => n.id === 'a')?.params).toEqual({});
    expect(r.groups.outer.nodes.find((n) => n.id === 'inner')?.params).toEqual({});
    const { doc: r2 } = run(d, { kind: 'removeInterfacePort', group: 'noisy', side: 'output', name: 't' });
    expect(r2.edges.map((e) => e.id)).toEqual(['e1', 'e3', 'e5', 'e6']);
    expect(r2.groups.outer.edges.map((e) => e.id)).toEqual(['o1']);
    expect(r2.groups.noisy.edges.map((e) => e.id)).toEqual(['i1', 'i2']);
    // the parsed document has no dangling wire
    const parsed = parseDocument(r2, { resolvePorts: fakeResolver });
    expect(parsed.diagnostics.filter((x) => x.severity === 'error')).toEqual([]);
  });

  it('its inverse restores the document exactly, wire order included', () => {
    const d = fixture();
    for (const [side, name] of [
      ['input', 'p'],
      ['input', 'scale'],
      ['output', 't'],
      ['output', 'u'],
    ] as const) {
      const { doc: r, inverse } = run(d, { kind: 'removeInterfacePort', group: 'noisy', side, name });
      expect(undo(r, inverse)).toEqual(d);
    }
  });
});

describe('moveInterfacePort and addInterfacePort', () => {
  it('reorders ports and moves them back', () => {
    const d = fixture();
    const { doc: r, inverse } = run(d, {
      kind: 'moveInterfacePort',
      group: 'noisy',
      side: 'input',
      name: 'scale',
      index: 0,
    });
    expect(r.groups.noisy.inputs.map((p) => p.name)).toEqual(['scale', 'p']);
    expect(undo(r, inverse)).toEqual(d);
    expect(
      applyOperation(d, { kind: 'moveInterfacePort', group: 'noisy', side: 'input', name: 'p', index: 2 }).ok,
    ).toBe(false);
  });

  it('adds a port at an index, with a valid type, and removes it on undo', () => {
    const d = fixture();
    const { doc: r, inverse } = run(d, {
      kind: 'addInterfacePort',
      group: 'noisy',
      side: 'input',
      port: { name: 'offset', type: 'vec3', default: [0, 0, 1] },
      index: 1,
    });
    expect(r.groups.noisy.inputs.map((p) => p.name)).toEqual(['p', 'offset', 'scale']);
    expect(undo(r, inverse)).toEqual(d);
    const bad = applyOperation(d, {
      kind: 'addInterfacePort',
      group: 'noisy',
      side: 'input',
      port: { name: 'q', type: 'mat3' as 'float' },
    });
    expect(bad.ok).toBe(false);
    expect(
      applyOperation(d, {
        kind: 'addInterfacePort',
        group: 'noisy',
        side: 'output',
        port: { name: 'u', type: 'float' },
      }).ok,
    ).toBe(false);
  });
});

describe('replaceGroup', () => {
  it('replaces a definition and restores it', () => {
    const d = fixture();
    const next = { ...d.groups.noisy, name: 'Renamed', origin: { id: 'saved1', version: 3 } };
    const { doc: r, inverse } = run(d, { kind: 'replaceGroup', group: next });
    expect(r.groups.noisy).toBe(next);
    expect(undo(r, inverse)).toEqual(d);
    expect(applyOperation(d, { kind: 'replaceGroup', group: { ...next, id: 'nope' } }).ok).toBe(false);
  });
});

describe('promoteParamOps', () => {
  it('adds an interface input holding the current value, wired from group/input; instances render as before', () => {
    const d = doc(
      [node('pos', 'input/position'), node('g', 'group', { group: 'k' }), node('out', 'output/surface')],
      [edge('e1', 'pos', 'out', 'g', 'p')],
      {
        k: {
          id: 'k',
          name: 'K',
          inputs: [{ name: 'p', type: 'vec3' }],
          outputs: [{ name: 't', type: 'float' }],
          nodes: [
            node('in', 'group/input'),
            node('noise', 'noise/perlin3', { params: { scale: 5 } }),
            node('o', 'group/output'),
          ],
          edges: [edge('k1', 'in', 'p', 'noise', 'p'), edge('k2', 'noise', 'out', 'o', 't')],
        },
      },
    );
    const plan = promoteParamOps(d, { group: 'k', node: 'noise', param: 'scale', type: 'float', value: 5 });
    if ('error' in plan) throw new Error(plan.error);
    expect(plan.name).toBe('scale');
    const r = applyTransaction(d, { ops: plan.ops }, context);
    if (!r.ok) throw new Error(r.error.message);
    const k = r.doc.groups.k;
    expect(k.inputs).toEqual([
      { name: 'p', type: 'vec3' },
      { name: 'scale', type: 'float', default: 5 },
    ]);
    expect(k.edges.at(-1)).toMatchObject({ from: { node: 'in', port: 'scale' }, to: { node: 'noise', port: 'scale' } });
    expect(r.doc.nodes).toBe(d.nodes);
    // a second promotion of the same name is numbered; a wired input cannot be promoted
    const again = promoteParamOps(r.doc, { group: 'k', node: 'noise', param: 'scale', type: 'float', value: 5 });
    expect('error' in again && again.error).toMatch(/wired/);
    const undone = applyTransaction(r.doc, r.inverse, context);
    expect(undone.ok && undone.doc).toEqual(d);
  });

  it('adds a group/input node when the group has none', () => {
    const d = doc([node('g', 'group', { group: 'k' })], [], {
      k: {
        id: 'k',
        name: 'K',
        inputs: [],
        outputs: [],
        nodes: [node('noise', 'noise/perlin3', { position: [100, 50] })],
        edges: [],
      },
    });
    const plan = promoteParamOps(d, { group: 'k', node: 'noise', param: 'scale', type: 'float', value: 1 });
    if ('error' in plan) throw new Error(plan.error);
    const r = applyTransaction(d, { ops: plan.ops }, context);
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    const input = r.doc.groups.k.nodes.find((n) => n.type === 'group/input');
    expect(input?.position[0]).toBeLessThan(100);
    expect(r.doc.groups.k.edges).toHaveLength(1);
  });
});

describe('format', () => {
  it('keeps a definition’s origin and a view path through parseDocument without warnings', () => {
    const d = fixture();
    const withOrigin: GraphDocument = {
      ...d,
      groups: { ...d.groups, noisy: { ...d.groups.noisy, origin: { id: 'my-turb', version: 2 } } },
      view: { x: 1, y: 2, zoom: 3, path: ['c', 'inner'] },
    };
    const parsed = parseDocument(JSON.stringify(withOrigin), { resolvePorts: fakeResolver });
    expect(parsed.diagnostics).toEqual([]);
    expect(parsed.ok && parsed.doc.groups.noisy.origin).toEqual({ id: 'my-turb', version: 2 });
    expect(parsed.ok && parsed.doc.view?.path).toEqual(['c', 'inner']);
  });
});

void groupScope;
void ROOT;
