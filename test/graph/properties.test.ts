/**
 * Property tests over random operation sequences and random input. Operations are drawn
 * as abstract "intents" (numbers) and interpreted against the current document, so every
 * sequence is meaningful whatever the document has become; refused ones are skipped.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { applyOperation } from '../../src/graph/applyOperation';
import type { Operation } from '../../src/graph/operation';
import { applyTransaction, type Transaction } from '../../src/graph/transaction';
import { UndoHistory } from '../../src/graph/history';
import { parseDocument } from '../../src/graph/parseDocument';
import { newId } from '../../src/graph/newId';
import { groupScope, ROOT, scopeGraph } from '../../src/graph/scopeGraph';
import type { GraphDocument, ParamValue, Scope } from '../../src/graph/types';
import { GROUP_INPUT_TYPE, GROUP_OUTPUT_TYPE, GROUP_TYPE, OUTPUT_TYPE } from '../../src/graph/types';
import { isPortsError } from '../../src/graph/portResolver';
import { portCompatible } from '../../src/graph/portCompatible';
import { FAKE_LIBRARY, fakeResolver } from './fakeResolver';
import { edge, node, noiseGraph } from './builders';
import { sortedDocument } from './sortedDocument';

const context = { resolvePorts: fakeResolver };
const TYPES = Object.keys(FAKE_LIBRARY).filter((t) => t !== OUTPUT_TYPE);
const KINDS = [
  'addNode',
  'addNode',
  'removeNode',
  'moveNode',
  'connect',
  'connect',
  'connect',
  'disconnect',
  'setParam',
  'clearParam',
  'setSetting',
  'clearSetting',
  'setCode',
  'relabel',
  'recolour',
  'setPreview',
  'addGroup',
  'removeGroup',
  'group',
  'ungroup',
  'view',
  'rename',
] as const;

interface Intent {
  readonly kind: (typeof KINDS)[number];
  readonly a: number;
  readonly b: number;
  readonly c: number;
  readonly x: number;
  readonly y: number;
  readonly value: ParamValue;
  readonly text: string;
}

const paramValue: fc.Arbitrary<ParamValue> = fc.oneof(
  fc.integer({ min: -1000, max: 1000 }),
  fc.double({ min: -10, max: 10, noNaN: true, noDefaultInfinity: true }).filter((n) => !Object.is(n, -0)),
  fc.boolean(),
  fc.array(fc.integer({ min: -5, max: 5 }), { minLength: 2, maxLength: 4 }),
  fc.record({
    interpolation: fc.constantFrom('linear' as const, 'constant' as const, 'smooth' as const),
    stops: fc.array(
      fc.record({
        pos: fc.constantFrom(0, 0.25, 0.5, 1),
        color: fc.tuple(fc.nat(1), fc.nat(1), fc.nat(1), fc.constant(1)),
      }),
      { minLength: 1, maxLength: 3 },
    ),
  }),
);

const intent: fc.Arbitrary<Intent> = fc.record({
  kind: fc.constantFrom(...KINDS),
  a: fc.nat(1000),
  b: fc.nat(1000),
  c: fc.nat(1000),
  x: fc.integer({ min: -500, max: 500 }),
  y: fc.integer({ min: -500, max: 500 }),
  value: paramValue,
  text: fc.string({ maxLength: 6 }),
});

/** A start document with a group definition and an instance of it, so group scopes get exercised. */
function start(): GraphDocument {
  const d = noiseGraph();
  return {
    ...d,
    nodes: [...d.nodes, node('inst', GROUP_TYPE, { group: 'pass', position: [100, 300] })],
    groups: {
      pass: {
        id: 'pass',
        name: 'Pass',
        inputs: [{ name: 'a', type: 'float' }],
        outputs: [{ name: 'out', type: 'float' }],
        nodes: [
          node('in', GROUP_INPUT_TYPE),
          node('add', 'math/add', { position: [50, 0] }),
          node('out', GROUP_OUTPUT_TYPE, { position: [100, 0] }),
        ],
        edges: [edge('g1', 'in', 'a', 'add', 'a'), edge('g2', 'add', 'out', 'out', 'out')],
      },
    },
  };
}

const pick = <T>(list: readonly T[], n: number): T | undefined =>
  list.length === 0 ? undefined : list[n % list.length];

/** The concrete operation an intent means for the current document, or undefined when it means nothing there. */
function toOperation(d: GraphDocument, i: Intent): Operation | undefined {
  const scopes: Scope[] = [ROOT, ...Object.keys(d.groups).map(groupScope)];
  const scope = pick(scopes, i.c)!;
  const graph = scopeGraph(d, scope)!;
  const ids = graph.nodes.map((n) => n.id);
  const target = pick(graph.nodes, i.a);
  const portsOf = (n: (typeof graph.nodes)[number]) => {
    const p = fakeResolver(n, scope, d);
    return p && !isPortsError(p) ? p : { inputs: [], outputs: [] };
  };
  switch (i.kind) {
    case 'addNode':
      return {
        kind: 'addNode',
        scope,
        node: node(newId(ids, 'n'), pick(TYPES, i.b)!, { position: [i.x, i.y] }),
        index: i.b % (ids.length + 1),
      };
    case 'removeNode':
      return target && { kind: 'removeNode', scope, node: target.id };
    case 'moveNode':
      return target && { kind: 'moveNode', scope, node: target.id, position: [i.x, i.y] };
    case 'connect': {
      const to = pick(graph.nodes, i.b);
      if (!target || !to) return undefined;
      const output = pick(portsOf(target).outputs, i.x);
      const input = pick(
        portsOf(to).inputs.filter((p) => p.connectable),
        i.y,
      );
      if (!output || !input) return undefined;
      return {
        kind: 'connect',
        scope,
        edge: edge(
          newId(
            graph.edges.map((e) => e.id),
            'e',
          ),
          target.id,
          output.name,
          to.id,
          input.name,
        ),
      };
    }
    case 'disconnect': {
      const e = pick(graph.edges, i.a);
      return e && { kind: 'disconnect', scope, edge: e.id };
    }
    case 'setParam':
    case 'clearParam': {
      if (!target) return undefined;
      const name = pick([...portsOf(target).inputs.map((p) => p.name), 'extra'], i.b)!;
      return i.kind === 'setParam'
        ? { kind: 'setParam', scope, node: target.id, name, value: i.value }
        : { kind: 'setParam', scope, node: target.id, name };
    }
    case 'setSetting':
      return (
        target && { kind: 'setSetting', scope, node: target.id, name: pick(['basis', 'mode'], i.b)!, value: i.text }
      );
    case 'clearSetting':
      return target && { kind: 'setSetting', scope, node: target.id, name: pick(['basis', 'mode'], i.b)! };
    case 'setCode':
      return (
        target && {
          kind: 'setCode',
          scope,
          node: target.id,
          code: i.b % 3 === 0 ? undefined : `float f(float x) { return x * ${i.x}.0; }`,
        }
      );
    case 'relabel':
      return target && { kind: 'relabel', scope, node: target.id, label: i.b % 3 === 0 ? undefined : i.text };
    case 'recolour':
      return (
        target && {
          kind: 'recolour',
          scope,
          node: target.id,
          color: i.b % 3 === 0 ? undefined : `#${(i.a * 9973).toString(16).padStart(6, '0').slice(-6)}`,
        }
      );
    case 'setPreview':
      return (
        target && {
          kind: 'setPreview',
          scope,
          node: target.id,
          preview: pick([undefined, 'slice', 'sphere', 'plot', 'off'] as const, i.b),
        }
      );
    case 'addGroup':
      return {
        kind: 'addGroup',
        group: { id: newId(Object.keys(d.groups), 'def'), name: i.text, inputs: [], outputs: [], nodes: [], edges: [] },
      };
    case 'removeGroup': {
      const id = pick(Object.keys(d.groups), i.a);
      return id === undefined ? undefined : { kind: 'removeGroup', group: id };
    }
    case 'group': {
      const candidates = graph.nodes.filter(
        (n) => n.type !== OUTPUT_TYPE && n.type !== GROUP_INPUT_TYPE && n.type !== GROUP_OUTPUT_TYPE,
      );
      const chosen = candidates.filter((_, k) => ((i.a >> k) & 1) === 1 || k === i.b % Math.max(1, candidates.length));
      return chosen.length === 0 ? undefined : { kind: 'group', scope, nodes: chosen.map((n) => n.id), name: i.text };
    }
    case 'ungroup': {
      const inst = pick(
        graph.nodes.filter((n) => n.type === GROUP_TYPE),
        i.a,
      );
      return inst && { kind: 'ungroup', scope, node: inst.id };
    }
    case 'view':
      return { kind: 'setView', view: i.b % 4 === 0 ? undefined : { x: i.x, y: i.y, zoom: 1 + (i.a % 8) / 4 } };
    case 'rename':
      return { kind: 'rename', name: i.b % 4 === 0 ? undefined : i.text };
  }
}

/** Applies the intents in turn; returns the document after each applied operation and each inverse. */
function play(
  d0: GraphDocument,
  intents: readonly Intent[],
): { doc: GraphDocument; inverses: Operation[][]; applied: Operation[] } {
  let d = d0;
  const inverses: Operation[][] = [];
  const applied: Operation[] = [];
  for (const i of intents) {
    const op = toOperation(d, i);
    if (!op) continue;
    const r = applyOperation(d, op, context);
    if (!r.ok) continue;
    d = r.doc;
    inverses.push(r.inverse);
    applied.push(op);
  }
  return { doc: d, inverses, applied };
}

/** A random valid graph: nodes in random order, each input wired (or not) from an earlier node, so no cycles. */
const randomDag: fc.Arbitrary<GraphDocument> = fc
  .record({
    types: fc.array(fc.constantFrom(...TYPES, GROUP_TYPE), { minLength: 1, maxLength: 10, size: 'max' }),
    positions: fc.array(fc.tuple(fc.integer({ min: -1000, max: 1000 }), fc.integer({ min: -1000, max: 1000 })), {
      minLength: 11,
      maxLength: 11,
    }),
    wires: fc.array(fc.nat(20), { minLength: 40, maxLength: 40 }),
    values: fc.array(fc.integer({ min: -9, max: 9 }), { minLength: 11, maxLength: 11 }),
    order: fc.array(fc.nat(), { minLength: 11, maxLength: 11 }),
  })
  .map(({ types, positions, wires, values, order }) => {
    const base = start();
    const nodes = [...types, OUTPUT_TYPE].map((type, k) =>
      node(`n${k}`, type, {
        position: positions[k],
        ...(type === GROUP_TYPE ? { group: 'pass' } : {}),
        params:
          type === 'input/value'
            ? { value: values[k] }
            : type === 'noise/perlin3'
              ? { scale: values[k], p: [1, 2, values[k]] }
              : {},
      }),
    );
    const edges = [];
    let w = 0;
    for (let k = 1; k < nodes.length; k++) {
      const ports = fakeResolver(nodes[k], ROOT, { ...base, nodes });
      if (!ports || isPortsError(ports)) continue;
      for (const input of ports.inputs.filter((p) => p.connectable)) {
        const pickFrom = wires[w++ % wires.length];
        if (pickFrom % 3 === 0) continue;
        const from = nodes[pickFrom % k];
        const fromPorts = fakeResolver(from, ROOT, { ...base, nodes });
        const output =
          fromPorts && !isPortsError(fromPorts)
            ? fromPorts.outputs.find((o) => portCompatible(o.type, input.type))
            : undefined;
        if (output) edges.push(edge(`w${edges.length}`, from.id, output.name, nodes[k].id, input.name));
      }
    }
    const shuffled = nodes
      .map((n, k) => [order[k], k, n] as const)
      .sort((a, b) => a[0] - b[0] || a[1] - b[1])
      .map((x) => x[2]);
    return { ...base, nodes: shuffled, edges: edges.reverse() };
  });

describe('properties', () => {
  it('(a) any sequence of operations followed by the inverses in reverse gives the original document', () => {
    fc.assert(
      fc.property(fc.array(intent, { maxLength: 40, size: 'max' }), (intents) => {
        const d0 = start();
        const { doc: d, inverses } = play(d0, intents);
        let back = d;
        for (const inverse of [...inverses].reverse()) {
          for (const op of inverse) {
            const r = applyOperation(back, op);
            if (!r.ok) throw new Error(`inverse ${op.kind} failed: ${r.error.message}`);
            back = r.doc;
          }
        }
        expect(back).toStrictEqual(d0);
      }),
      { numRuns: 150 },
    );
  });

  it('(a2) operations never produce a document the schema rejects', () => {
    fc.assert(
      fc.property(fc.array(intent, { maxLength: 40, size: 'max' }), (intents) => {
        const { doc: d } = play(start(), intents);
        const r = parseDocument(JSON.stringify(d), context);
        expect(
          r.diagnostics.filter((x) =>
            [
              'schema',
              'json-syntax',
              'reserved-key',
              'duplicate-node-id',
              'duplicate-edge-id',
              'missing-node',
              'multiple-inputs',
              'cycle',
              'missing-group',
              'recursive-group',
              'invalid-id',
            ].includes(x.code),
          ),
        ).toEqual([]);
      }),
      { numRuns: 100 },
    );
  });

  it('(b) undo all then redo all returns to the same document, with drags squashed', () => {
    fc.assert(
      fc.property(
        fc.array(fc.tuple(fc.array(intent, { minLength: 1, maxLength: 3 }), fc.boolean()), { maxLength: 10 }),
        (steps) => {
          const h = new UndoHistory();
          const d0 = start();
          let d = d0;
          for (const [intents, asDrag] of steps) {
            if (asDrag) h.mark();
            for (const i of intents) {
              const op = toOperation(d, i);
              if (!op) continue;
              const tr: Transaction = { ops: [op] };
              const r = applyTransaction(d, tr, context);
              if (!r.ok) continue;
              h.record(tr, r.inverse);
              d = r.doc;
            }
            if (asDrag) h.squash();
          }
          const final = d;
          while (h.canUndo) d = h.undo(d)!;
          expect(d).toStrictEqual(d0);
          while (h.canRedo) d = h.redo(d)!;
          expect(d).toStrictEqual(final);
        },
      ),
      { numRuns: 100 },
    );
  });

  it('(c) group then ungroup restores the nodes and wires (list order aside) and drops the definition', () => {
    fc.assert(
      fc.property(randomDag, fc.nat(), (d, mask) => {
        const candidates = d.nodes.filter((n) => n.type !== OUTPUT_TYPE);
        const chosen = candidates.filter((_, k) => ((mask >> k) & 1) === 1);
        const errorsOf = (x: GraphDocument) =>
          parseDocument(x, context).diagnostics.filter((e) => e.severity === 'error');
        expect(errorsOf(d)).toEqual([]);
        if (chosen.length === 0) return;
        const g = applyOperation(
          d,
          { kind: 'group', scope: ROOT, nodes: chosen.map((n) => n.id), group: 'G', instance: 'G' },
          context,
        );
        if (!g.ok) {
          // The one refusal a valid selection can get: an outside node sits between grouped ones.
          expect(g.error.code).toBe('cycle');
          return;
        }
        expect(errorsOf(g.doc)).toEqual([]);
        const u = applyOperation(g.doc, { kind: 'ungroup', scope: ROOT, node: 'G' });
        if (!u.ok) throw new Error(u.error.message);
        expect(sortedDocument(u.doc)).toStrictEqual(sortedDocument(d));
      }),
      { numRuns: 200 },
    );
  });

  it('(d) random JSON garbage never throws and always yields a document or messages', () => {
    const valid = JSON.stringify(start());
    const garbage = fc.oneof(
      fc.jsonValue(),
      fc.anything(),
      fc.string(),
      fc.nat(valid.length).map((n) => valid.slice(0, n)),
      fc
        .tuple(fc.nat(valid.length), fc.string({ maxLength: 3 }))
        .map(([n, s]) => valid.slice(0, n) + s + valid.slice(n + 1)),
      fc
        .tuple(fc.constantFrom('nodes', 'edges', 'groups', 'view', 'format', 'name'), fc.jsonValue())
        .map(([key, v]) => ({ ...start(), [key]: v })),
      fc
        .tuple(
          fc.nat(10),
          fc.constantFrom('id', 'type', 'position', 'params', 'label', 'group', 'settings'),
          fc.jsonValue(),
        )
        .map(([k, key, v]) => {
          const d = start();
          return { ...d, nodes: d.nodes.map((n, i) => (i === k % d.nodes.length ? { ...n, [key]: v } : n)) };
        }),
    );
    fc.assert(
      fc.property(garbage, (input) => {
        const r = parseDocument(input, context);
        for (const d of r.diagnostics) expect(d.message.length).toBeGreaterThan(5);
        if (r.ok) expect(r.doc.format).toBe('texgraph/1');
        else expect(r.diagnostics.some((d) => d.severity === 'error')).toBe(true);
      }),
      { numRuns: 400 },
    );
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
  });
});
