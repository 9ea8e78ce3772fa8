// Grouping changes the program's structure, never its values: for the example graphs, the
// graph with some of its nodes grouped (and a group nested in that group) computes the
// same bits as the graph itself, sampled on the GPU (Mesa) at many points; and the group
// function is emitted once however many instances call it.
import { readFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { compile } from '../../src/compiler/compile';
import { portResolver } from '../../src/compiler/resolvePorts';
import { applyOperation } from '../../src/graph/applyOperation';
import { parseDocument } from '../../src/graph/parseDocument';
import type { GraphDocument } from '../../src/graph/types';
import { sampleGraph } from '../../src/node/sample';
import { closeSharedDevice } from '../../src/node/sharedDevice';
import { requireMesa } from '../support/requireTools';

function example(file: string): GraphDocument {
  const r = parseDocument(readFileSync(`public/examples/${file}`, 'utf8'), { resolvePorts: portResolver });
  if (!r.ok) throw new Error(`${file}: ${r.diagnostics.map((d) => d.message).join('; ')}`);
  return r.doc;
}

function group(
  doc: GraphDocument,
  nodes: string[],
  scope: { kind: 'root' } | { kind: 'group'; id: string } = { kind: 'root' },
  id = 'grouped',
): GraphDocument {
  const r = applyOperation(
    doc,
    { kind: 'group', scope, nodes, group: id, instance: id, name: id },
    { resolvePorts: portResolver },
  );
  if (!r.ok) throw new Error(r.error.message);
  return r.doc;
}

/** 64 points over a slab of texture space. */
const POINTS: number[][] = Array.from({ length: 64 }, (_, i) => [
  ((i % 8) - 3.5) * 0.37,
  (Math.floor(i / 8) - 3.5) * 0.29,
  0.1 * (i % 5),
]);

describe('grouped graphs compute the same values', () => {
  beforeAll(() => {
    requireMesa();
  });
  afterAll(() => closeSharedDevice());

  const cases: [string, string[], string[]][] = [
    // file, nodes to group, nodes of that group to group again inside it
    ['marble.json', ['scale', 'rotate', 'turbulence', 'strength', 'stripes'], ['turbulence', 'strength']],
    ['listing3-turbulence.json', [], []],
    ['wood.json', [], []],
  ];

  for (const [file, picked, nested] of cases) {
    it(`${file}: grouped, and grouped again inside, the same bits at 64 points`, async () => {
      const doc = example(file);
      const inner = picked.length
        ? picked
        : doc.nodes
            .filter((n) => n.type !== 'output/surface' && n.type !== 'input/position')
            .map((n) => n.id)
            .slice(0, 4);
      const once = group(doc, inner);
      const twice = group(once, nested.length ? nested : inner.slice(1, 3), { kind: 'group', id: 'grouped' }, 'inner');
      for (const d of [once, twice]) {
        const r = compile(d);
        expect(r.diagnostics.filter((x) => x.severity === 'error')).toEqual([]);
        expect((r.source.match(/^void g\d+\(/gm) ?? []).length).toBe(Object.keys(d.groups).length);
      }
      const reference = await sampleGraph(doc, POINTS);
      expect(
        new Set(reference.map((v) => JSON.stringify(v))).size,
        'the texture varies over the points',
      ).toBeGreaterThan(20);
      expect(await sampleGraph(once, POINTS)).toEqual(reference);
      expect(await sampleGraph(twice, POINTS)).toEqual(reference);
    });
  }
});
