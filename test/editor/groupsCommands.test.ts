// The group commands over a real store and scene (no browser): Ctrl+G and naming,
// Ctrl+Alt+G restoring the graph, undo and redo across them, Tab in and out, promoting a
// parameter, interface edits, saved nodes inserted and updated, group nodes pasted with
// their definitions (into other documents and at other depths).
import { describe, expect, it } from 'vitest';
import type { Camera } from '../../src/editor/camera';
import { EditorStore } from '../../src/session/EditorStore';
import { copyNodes, instantiate, parseClipboard } from '../../src/editor/clipboard';
import { GroupCommands, type GroupHost } from '../../src/editor/scopes/GroupCommands';
import { Scene } from '../../src/editor/scopes/Scene';
import { hitScene } from '../../src/editor/scopes/hitScene';
import { graphAtPath, type ScopePath } from '../../src/editor/scopes/scopePath';
import type { SavedNode } from '../../src/editor/scopes/savedNode';
import { compile } from '../../src/compiler/compile';
import { applyTransaction } from '../../src/graph/transaction';
import type { Operation } from '../../src/graph/operation';
import type { GraphDocument, NodeInstance } from '../../src/graph/types';
import { editorPortResolver } from '../../src/session/EditorStore';

const node = (id: string, type: string, x = 0, y = 0, extra: Partial<NodeInstance> = {}): NodeInstance => ({
  id,
  type,
  position: [x, y],
  params: {},
  ...extra,
});
const edge = (id: string, a: string, ap: string, b: string, bp: string) => ({
  id,
  from: { node: a, port: ap },
  to: { node: b, port: bp },
});

/** position -> perlin -> abs ; perlin(scale x2) -> abs -> * 0.5 ; sum -> ramp -> output. */
function marble(): GraphDocument {
  return {
    format: 'texgraph/1',
    nodes: [
      node('pos', 'input/position', -800, 0),
      node('n1', 'noise/perlin3', -500, 0),
      node('a1', 'math/abs', -300, 0),
      node('s2', 'coord/scale', -700, 400, { params: { uniform_factor: 2 } }),
      node('n2', 'noise/perlin3', -500, 400),
      node('a2', 'math/abs', -300, 400),
      node('h', 'math/multiply', -100, 400, { params: { b: 0.5 } }),
      node('sum', 'math/add', 100, 0),
      node('ramp', 'color/ramp', 300, 0),
      node('out', 'output/surface', 500, 0),
    ],
    edges: [
      edge('e1', 'pos', 'out', 'n1', 'p'),
      edge('e2', 'pos', 'out', 's2', 'p'),
      edge('e3', 's2', 'out', 'n2', 'p'),
      edge('e4', 'n1', 'out', 'a1', 'x'),
      edge('e5', 'n2', 'out', 'a2', 'x'),
      edge('e6', 'a2', 'out', 'h', 'a'),
      edge('e7', 'a1', 'out', 'sum', 'a'),
      edge('e8', 'h', 'out', 'sum', 'b'),
      edge('e9', 'sum', 'out', 'ramp', 't'),
      edge('e10', 'ramp', 'out', 'out', 'color'),
    ],
    groups: {},
  };
}

const TURBULENCE = ['n1', 'a1', 's2', 'n2', 'a2', 'h', 'sum'];

/** A host recording what the commands ask of the editor. */
class Host implements GroupHost {
  readonly store: EditorStore;
  readonly scene: Scene;
  camera: Camera = { x: 0, y: 0, zoom: 1, width: 1000, height: 700 };
  selection = new Set<string>();
  selectionPath: ScopePath = [];
  viewPath: ScopePath = [];
  entries: { value: string; commit: (text: string) => void }[] = [];
  animations: Camera[] = [];
  messages: string[] = [];

  constructor(doc: GraphDocument) {
    this.store = new EditorStore(doc);
    this.scene = new Scene(doc);
    this.store.subscribe((d) => this.scene.setDoc(d));
  }
  setSelection(ids: Iterable<string>, _active?: string | null, path: ScopePath = []): void {
    this.selection = new Set(ids);
    this.selectionPath = path;
  }
  animateTo(target: Camera): void {
    this.animations.push(target);
  }
  hitAtScreen(screen: { x: number; y: number }) {
    const doc = this.store.doc;
    return hitScene(this.scene, this.camera, screen, {
      order: (p) => graphAtPath(doc, p)?.nodes.map((n) => n.id) ?? [],
      edges: (p) => graphAtPath(doc, p)?.edges ?? [],
    });
  }
  screenRectOf(rect: { x: number; y: number; w: number; h: number }) {
    return rect;
  }
  textEntry(_rect: unknown, value: string, commit: (text: string) => void): void {
    this.entries.push({ value, commit });
  }
  notify(message: string): void {
    this.messages.push(message);
  }
}

const sorted = (d: GraphDocument) => {
  const by = <T extends { id: string }>(l: readonly T[]) => [...l].sort((a, b) => a.id.localeCompare(b.id));
  return { nodes: by(d.nodes), edges: by(d.edges), groups: d.groups };
};

function grouped(): { host: Host; g: GroupCommands; instance: string; group: string } {
  const host = new Host(marble());
  const g = new GroupCommands(host);
  host.setSelection([...TURBULENCE, 'out'], null, []);
  g.groupSelection();
  const instance = [...host.selection][0];
  const group = host.store.doc.nodes.find((n) => n.id === instance)!.group!;
  return { host, g, instance, group };
}

describe('Ctrl+G and Ctrl+Alt+G', () => {
  it('groups the selection (leaving the output out), selects the group node and asks for its name', () => {
    const { host, instance, group } = grouped();
    const doc = host.store.doc;
    expect(doc.nodes.map((n) => n.id).sort()).toEqual(['out', 'pos', 'ramp', instance].sort());
    expect(doc.groups[group].inputs.map((p) => p.name)).toEqual(['p']);
    expect(doc.groups[group].outputs.map((p) => p.name)).toEqual(['out']);
    expect(host.entries).toHaveLength(1);
    host.entries[0].commit('turbulence');
    expect(host.store.doc.groups[group].name).toBe('turbulence');
    // one compile of the grouped graph, with the group emitted as one function
    const r = compile(host.store.doc);
    expect(r.diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
    expect((r.source.match(/^void g0\(/gm) ?? []).length).toBe(1);
  });

  it('ungroup restores every node and wire; undo and redo walk through both', () => {
    const { host, g, instance } = grouped();
    const original = marble();
    host.setSelection([instance], instance, []);
    g.ungroupSelection();
    expect(sorted(host.store.doc)).toEqual(sorted(original));
    expect([...host.selection].sort()).toEqual([...TURBULENCE].sort());
    host.store.undo();
    expect(host.store.doc.nodes.some((n) => n.id === instance)).toBe(true);
    host.store.undo();
    expect(host.store.doc).toEqual(original);
    host.store.redo();
    host.store.redo();
    expect(sorted(host.store.doc)).toEqual(sorted(original));
  });

  it('says what to do when nothing groupable is selected', () => {
    const host = new Host(marble());
    const g = new GroupCommands(host);
    host.setSelection(['out'], null, []);
    g.groupSelection();
    expect(host.store.canUndo).toBe(false);
    expect(host.messages[0]).toMatch(/stay where they are/);
  });
});

describe('Tab', () => {
  it('enters the group under the cursor and leaves the group the view is in', () => {
    const { host, g, instance } = grouped();
    const l = host.scene.layouts([]).get(instance)!;
    host.camera = { ...host.camera, x: l.header.x + 20, y: l.header.y + 10, zoom: 1 };
    g.tab({ x: 500, y: 350 });
    expect(host.animations.at(-1)?.path).toEqual([instance]);
    host.viewPath = [instance];
    host.camera = { x: 0, y: 0, zoom: 1, width: 1000, height: 700, path: [instance] };
    // the cursor over the group the view is already in (its node's body, around the frame): out to the root, the group node in view
    g.tab({ x: 2, y: 2 });
    const out = host.animations.at(-1)!;
    expect(out.path).toEqual([]);
    expect(out.x).toBeCloseTo(l.rect.x + l.rect.w / 2, 6);
  });
});

describe('interface edits and promotion', () => {
  it('promotes an inner parameter: the group node gets it as an input holding the current value', () => {
    const { host, g, instance, group } = grouped();
    expect(g.promote([instance], 'h', 'b')).toBe(true);
    const def = host.store.doc.groups[group];
    expect(def.inputs.at(-1)).toEqual({ name: 'b', type: 'float', default: 0.5 });
    const widget = host.scene
      .layouts([])
      .get(instance)!
      .widgets.find((w) => w.param === 'b');
    expect(widget?.kind).toBe('slider');
    expect(widget?.value).toBe(0.5);
    // a parameter that takes no wire cannot be promoted
    expect(g.promote([instance], 'h', 'nope')).toBe(false);
  });

  it('adds, renames, moves and removes ports', () => {
    const { host, g, group } = grouped();
    expect(g.addPort(group, 'input', 'vec3')).toBe(true);
    expect(g.renamePort(group, 'input', 'input', 'offset')).toBe(true);
    expect(g.movePort(group, 'input', 'offset', 0)).toBe(true);
    expect(host.store.doc.groups[group].inputs.map((p) => p.name)).toEqual(['offset', 'p']);
    expect(g.removePort(group, 'input', 'offset')).toBe(true);
    expect(host.store.doc.groups[group].inputs.map((p) => p.name)).toEqual(['p']);
    expect(g.renamePort(group, 'output', 'out', 'turbulence')).toBe(true);
    expect(host.store.doc.edges.some((e) => e.from.port === 'turbulence' && e.to.node === 'ramp')).toBe(true);
  });
});

describe('saved nodes and pasting', () => {
  function savedFrom(host: Host, group: string, version = 1): SavedNode {
    const { origin: _o, ...def } = host.store.doc.groups[group];
    void _o;
    return { id: 'my-turb', name: def.name, version, savedAt: 0, root: group, groups: { [group]: def } };
  }

  it('inserts a saved node into another document, marked with its origin, and updates it to a newer version', () => {
    const { host, group } = grouped();
    const saved = savedFrom(host, group);
    const other = new Host({
      format: 'texgraph/1',
      nodes: [node('group1', 'math/add'), node('o', 'output/surface')],
      edges: [],
      groups: { [group]: { id: group, name: 'other', inputs: [], outputs: [], nodes: [], edges: [] } },
    });
    const g2 = new GroupCommands(other);
    const ins = g2.insertSaved(saved, { kind: 'root' });
    if (typeof ins === 'string') throw new Error(ins);
    // the id is taken by a different definition: a fresh one
    expect(ins.group).not.toBe(group);
    expect(
      other.store.dispatch({
        ops: [
          ...ins.ops,
          { kind: 'addNode', scope: { kind: 'root' }, node: node('t', 'group', 0, 0, { group: ins.group }) },
          { kind: 'connect', scope: { kind: 'root' }, edge: edge('w', 't', 'out', 'o', 'color') },
        ],
      }),
    ).toBe(true);
    expect(other.store.doc.groups[ins.group].origin).toEqual({ id: 'my-turb', version: 1 });
    // version 2 drops the output the document wires: the wire goes, the rest stays
    const v2: SavedNode = {
      ...saved,
      version: 2,
      groups: {
        [group]: {
          ...saved.groups[group],
          name: 'turbulence 2',
          outputs: [{ name: 't', type: 'float' }],
          edges: saved.groups[group].edges.map((e) =>
            e.to.port === 'out' && e.to.node === 'output' ? { ...e, to: { ...e.to, port: 't' } } : e,
          ),
        },
      },
    };
    expect(g2.updateFromSaved(ins.group, v2)).toBe(true);
    const def = other.store.doc.groups[ins.group];
    expect(def.name).toBe('turbulence 2');
    expect(def.origin).toEqual({ id: 'my-turb', version: 2 });
    expect(other.store.doc.edges.some((e) => e.id === 'w')).toBe(false);
    // and it is one undo step
    other.store.undo();
    expect(other.store.doc.groups[ins.group].origin?.version).toBe(1);
  });

  it('copying a group node carries its definitions; pasting reuses identical ones and refuses a group inside itself', () => {
    const { host, instance, group } = grouped();
    const doc = host.store.doc;
    const data = parseClipboard(JSON.stringify(copyNodes(doc.nodes, doc.edges, new Set([instance]), doc.groups)))!;
    expect(Object.keys(data.groups ?? {})).toEqual([group]);
    const g = new GroupCommands(host);
    // into the same document: the same definition, no new one
    const same = g.pasteGroups(data, { kind: 'root' });
    if (typeof same === 'string') throw new Error(same);
    expect(same.ops).toEqual([]);
    // into the group itself: refused with a reason
    expect(g.pasteGroups(data, { kind: 'group', id: group })).toMatch(/inside itself/);
    // into an empty document: the definition comes along and the result compiles
    const empty = new Host({ format: 'texgraph/1', nodes: [node('o', 'output/surface')], edges: [], groups: {} });
    const pasted = new GroupCommands(empty).pasteGroups(data, { kind: 'root' });
    if (typeof pasted === 'string') throw new Error(pasted);
    const { nodes } = instantiate(pasted.data, ['o'], [], [0, 0]);
    const ops: Operation[] = [
      ...pasted.ops,
      ...nodes.map((n) => ({ kind: 'addNode' as const, scope: { kind: 'root' as const }, node: n })),
      { kind: 'connect', scope: { kind: 'root' }, edge: edge('w', nodes[0].id, 'out', 'o', 'color') },
    ];
    const r = applyTransaction(empty.store.doc, { ops }, { resolvePorts: editorPortResolver });
    expect(r.ok).toBe(true);
    if (r.ok) expect(compile(r.doc).diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
  });

  it('pasting into another depth: a copied inner node lands inside a group of another document', () => {
    const { host, instance, group } = grouped();
    const inner = host.store.doc.groups[group];
    const data = copyNodes(inner.nodes, inner.edges, new Set(['n1', 'a1']), host.store.doc.groups);
    expect(data.edges.map((e) => e.id)).toEqual(['e4']);
    const { nodes, edges } = instantiate(
      data,
      inner.nodes.map((n) => n.id),
      inner.edges.map((e) => e.id),
      [0, 800],
    );
    const scope = { kind: 'group' as const, id: group };
    const r = host.store.dispatch({
      ops: [
        ...nodes.map((n) => ({ kind: 'addNode' as const, scope, node: n })),
        ...edges.map((e) => ({ kind: 'addEdge' as const, scope, edge: e })),
      ],
    });
    expect(r).toBe(true);
    expect(host.store.doc.groups[group].nodes.length).toBe(inner.nodes.length + 2);
    expect(host.scene.layouts([instance]).size).toBe(inner.nodes.length + 2);
  });
});
