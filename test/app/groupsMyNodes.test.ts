// My nodes without a browser (no IndexedDB: the saved nodes live in memory): saving a
// group with the definitions nested in it, saving again as the next version, export and
// import of the file (new nodes added, newer versions replacing older, the rest kept,
// broken entries reported with the reason).
import { describe, expect, it } from 'vitest';
import { MyNodes } from '../../src/app/MyNodes';
import { savedNodeProblem } from '../../src/editor/scopes/savedNode';
import type { GraphDocument, GroupDefinition, NodeInstance } from '../../src/graph/types';

const node = (id: string, type: string, extra: Partial<NodeInstance> = {}): NodeInstance => ({
  id,
  type,
  position: [0, 0],
  params: {},
  ...extra,
});
const def = (id: string, nodes: NodeInstance[], extra: Partial<GroupDefinition> = {}): GroupDefinition => ({
  id,
  name: id.toUpperCase(),
  inputs: [],
  outputs: [{ name: 'y', type: 'float' }],
  nodes,
  edges: [],
  ...extra,
});

function doc(): GraphDocument {
  const inner = def('inner', [node('n', 'noise/perlin3'), node('o', 'group/output')]);
  const outer = def('outer', [node('i', 'group', { group: 'inner' }), node('o', 'group/output')]);
  const unrelated = def('other', []);
  return {
    format: 'texgraph/1',
    nodes: [node('g', 'group', { group: 'outer' })],
    edges: [],
    groups: { inner, outer, other: unrelated },
  };
}

describe('MyNodes', () => {
  it('saves a group with what is nested in it, then saves it again as version 2', async () => {
    const my = new MyNodes();
    await my.ready;
    const d = doc();
    const first = await my.save(d.groups.outer, d);
    expect(first.version).toBe(1);
    expect(first.root).toBe('outer');
    expect(Object.keys(first.groups).sort()).toEqual(['inner', 'outer']);
    expect(savedNodeProblem(first)).toBeNull();
    const again = await my.save({ ...d.groups.outer, name: 'Renamed', origin: { id: first.id, version: 1 } }, d);
    expect(again.id).toBe(first.id);
    expect(again.version).toBe(2);
    expect(again.groups.outer.origin).toBeUndefined();
    expect(my.all.map((n) => n.name)).toEqual(['Renamed']);
  });

  it('exports and imports: new added, newer replacing, same or older kept, broken ones reported', async () => {
    const a = new MyNodes();
    const d = doc();
    const saved = await a.save(d.groups.outer, d);
    const text = a.exportText();
    const b = new MyNodes();
    expect(await b.importText(text)).toEqual({ added: 1, updated: 0, kept: 0, problems: [], warnings: [] });
    expect(b.get(saved.id)?.version).toBe(1);
    expect(await b.importText(text)).toMatchObject({ added: 0, updated: 0, kept: 1 });
    await a.save({ ...d.groups.outer, origin: { id: saved.id, version: 1 } }, d);
    expect(await b.importText(a.exportText())).toMatchObject({ updated: 1 });
    expect(b.get(saved.id)?.version).toBe(2);
    const broken = JSON.stringify({
      format: 'texgraph/nodes',
      nodes: [
        {
          id: 'x',
          name: 'X',
          version: 1,
          root: 'r',
          groups: { r: def('r', [node('i', 'group', { group: 'missing' })]) },
        },
      ],
    });
    const r = await b.importText(broken);
    expect(r.added).toBe(0);
    expect(r.problems[0]).toMatch(/uses group "missing"/);
    expect((await b.importText('{"format":"texgraph/1"}')).problems[0]).toMatch(/not a texgraph nodes file/);
    expect((await b.importText('nope')).problems[0]).toMatch(/not JSON/);
  });

  it('tells listeners about changes', async () => {
    const my = new MyNodes();
    let calls = 0;
    my.onChange(() => calls++);
    const d = doc();
    await my.save(d.groups.inner, d);
    await my.remove(my.all[0].id);
    expect(calls).toBeGreaterThanOrEqual(2);
    expect(my.all).toEqual([]);
  });
});
