// Placeholders for unknown node types, as the app reads documents: the file opens with a
// warning per unknown node, the node keeps its JSON byte for byte through a save, the
// editor shows the ports its wires name (types from the other ends), it can be moved,
// relabelled, copied and deleted, and only targets that depend on it fail to compile
// (naming it); the others compile to GLSL the reference compiler accepts.
import { describe, expect, it } from 'vitest';
import { readDocument, placeholderSummary } from '../../src/app/readDocument';
import { compile } from '../../src/compiler/compile';
import { EditorStore } from '../../src/session/EditorStore';
import { layoutNode } from '../../src/editor/layout';
import { nodePortsOf } from '../../src/session/nodePorts';
import { isPlaceholderNode, placeholderRows } from '../../src/session/placeholderNode';
import { copyNodes, instantiate } from '../../src/editor/clipboard';
import type { GraphDocument } from '../../src/graph/types';
import { validateGlsl } from '../../src/node/glslang';
import { requireGlslang } from '../support/requireTools';

const FUTURE = {
  id: 'fx',
  type: 'future/warp',
  label: 'Warp',
  position: [300, 0],
  params: { amount: 0.25, dir: [1, 0, 0], mode: 'spiral' },
  settings: { quality: 'high' },
};

/** A graph: noise -> future/warp -> output.color, and noise -> ramp (not through the placeholder). */
function fileText(): string {
  return JSON.stringify({
    format: 'texgraph/1',
    name: 'from the future',
    nodes: [
      { id: 'noise', type: 'noise/perlin3', position: [0, 0], params: {} },
      FUTURE,
      { id: 'ramp', type: 'color/ramp', position: [300, 300], params: {} },
      { id: 'output1', type: 'output/surface', position: [600, 0], params: {} },
    ],
    edges: [
      { id: 'e1', from: { node: 'noise', port: 'out' }, to: { node: 'fx', port: 'x' } },
      { id: 'e2', from: { node: 'fx', port: 'rgba' }, to: { node: 'output1', port: 'color' } },
      { id: 'e3', from: { node: 'noise', port: 'out' }, to: { node: 'ramp', port: 't' } },
    ],
    groups: {},
  });
}

function open(text = fileText()): GraphDocument {
  const r = readDocument(text);
  if (!r.ok) throw new Error(r.diagnostics.map((d) => d.message).join('\n'));
  return r.doc;
}

describe('readDocument keeps unknown node types as placeholders', () => {
  it('opens the file with a warning naming the node and its type', () => {
    const r = readDocument(fileText());
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.placeholders).toEqual([{ scope: { kind: 'root' }, node: 'fx' }]);
    const w = r.diagnostics.filter((d) => d.code === 'unknown-node-type');
    expect(w).toHaveLength(1);
    expect(w[0].severity).toBe('warning');
    expect(w[0].jsonPath).toEqual(['nodes', 1, 'type']);
    expect(placeholderSummary(r)).toContain('future/warp');
  });

  it('writes the node back unchanged: its JSON is the same bytes after open and save', () => {
    const doc = open();
    const saved = JSON.parse(JSON.stringify(doc, null, 2)) as GraphDocument;
    expect(JSON.stringify(saved.nodes.find((n) => n.id === 'fx'))).toBe(JSON.stringify(FUTURE));
    // and again: open the saved file
    expect(JSON.stringify(open(JSON.stringify(saved)).nodes[1])).toBe(JSON.stringify(FUTURE));
  });

  it('keeps refusing broken files and other format versions', () => {
    const broken = readDocument(
      '{"format":"texgraph/1","nodes":[{"id":"a","type":"noise/perlin3","position":["x",0],"params":{}}],"edges":[],"groups":{}}',
    );
    expect(broken.ok).toBe(false);
    expect(broken.diagnostics[0].jsonPath?.slice(0, 2)).toEqual(['nodes', 0]);
    const future = readDocument(fileText().replace('texgraph/1', 'texgraph/9'));
    expect(future.ok).toBe(false);
    expect(future.diagnostics.some((d) => /texgraph\/9/.test(d.message))).toBe(true);
    expect(readDocument('{"format":"texgraph/1",').ok).toBe(false);
  });

  it('a placeholder inside a group definition is listed in its scope', () => {
    const text = JSON.stringify({
      format: 'texgraph/1',
      nodes: [
        { id: 'g1', type: 'group', group: 'G', position: [0, 0], params: {} },
        { id: 'output1', type: 'output/surface', position: [300, 0], params: {} },
      ],
      edges: [],
      groups: {
        G: {
          id: 'G',
          name: 'G',
          inputs: [],
          outputs: [],
          nodes: [{ id: 'q', type: 'plugin/thing', position: [0, 0], params: {} }],
          edges: [],
        },
      },
    });
    const r = readDocument(text);
    expect(r.ok && r.placeholders).toEqual([{ scope: { kind: 'group', id: 'G' }, node: 'q' }]);
  });
});

describe('placeholders in the editor', () => {
  it('has the ports its wires name, typed by the other ends', () => {
    const doc = open();
    const fx = doc.nodes[1];
    expect(isPlaceholderNode(fx)).toBe(true);
    expect(isPlaceholderNode(doc.nodes[0])).toBe(false);
    const ports = nodePortsOf(doc, fx);
    // perlin3's output is a float; the surface's color input is a vec4
    expect(ports.inputs.map((p) => [p.name, p.type])).toEqual([['x', 'float']]);
    expect(ports.outputs.map((p) => [p.name, p.type])).toEqual([['rgba', 'vec4']]);
  });

  it('is laid out with sockets for its wires, no preview and its stored values as rows', () => {
    const doc = open();
    const l = layoutNode(doc, doc.nodes[1], new Set(['x']));
    expect(l.preview).toBeNull();
    expect(l.inputs.map((p) => p.name)).toEqual(['x']);
    expect(l.outputs.map((p) => p.name)).toEqual(['rgba']);
    expect(l.placeholder?.rows).toEqual([
      { name: 'amount', value: '0.25' },
      { name: 'dir', value: '(1, 0, 0)' },
      { name: 'mode', value: '"spiral"' },
      { name: 'quality', value: '"high"' },
    ]);
    expect(placeholderRows(doc.nodes[1])).toHaveLength(4);
    // the box lies inside the card
    expect(l.placeholder!.rect.y + l.placeholder!.rect.h).toBeLessThanOrEqual(l.rect.y + l.rect.h);
  });

  it('can be moved, relabelled, copied and deleted (undo brings it back unchanged)', () => {
    const doc = open();
    const store = new EditorStore(doc);
    const root = { kind: 'root' } as const;
    expect(store.dispatch({ ops: [{ kind: 'moveNode', scope: root, node: 'fx', position: [10, 20] }] })).toBe(true);
    expect(store.dispatch({ ops: [{ kind: 'relabel', scope: root, node: 'fx', label: 'Renamed' }] })).toBe(true);
    const fx = store.doc.nodes.find((n) => n.id === 'fx')!;
    expect(fx.position).toEqual([10, 20]);
    expect(fx.label).toBe('Renamed');
    expect(fx.params).toEqual(FUTURE.params);
    const copy = copyNodes(store.doc.nodes, store.doc.edges, new Set(['fx', 'noise']));
    const { nodes, edges } = instantiate(
      copy,
      store.doc.nodes.map((n) => n.id),
      store.doc.edges.map((e) => e.id),
      [0, 500],
    );
    expect(
      store.dispatch({
        ops: [
          ...nodes.map((node) => ({ kind: 'addNode' as const, scope: root, node })),
          ...edges.map((edge) => ({ kind: 'addEdge' as const, scope: root, edge })),
        ],
      }),
    ).toBe(true);
    const pasted = store.doc.nodes.find((n) => n.type === 'future/warp' && n.id !== 'fx')!;
    expect(pasted.params).toEqual(FUTURE.params);
    expect(store.dispatch({ ops: [{ kind: 'removeNode', scope: root, node: 'fx' }] })).toBe(true);
    expect(store.doc.nodes.some((n) => n.id === 'fx')).toBe(false);
    store.undo();
    store.undo();
    store.undo();
    store.undo();
    expect(JSON.stringify(store.doc.nodes[1])).toBe(JSON.stringify(FUTURE));
  });

  it('never compiles: targets that need it name it, the others compile to valid GLSL', () => {
    requireGlslang();
    const doc = open();
    const out = compile(doc);
    expect(out.source).toBe('');
    const err = out.diagnostics.find((d) => d.severity === 'error');
    expect(err?.node).toBe('fx');
    expect(err?.message).toContain('future/warp');
    const ramp = compile(doc, { target: { kind: 'node', node: 'ramp' } });
    expect(ramp.diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
    expect(validateGlsl(ramp.source).ok).toBe(true);
  });
});

describe('a code node whose code does not parse, saved with its wires (the user was typing)', () => {
  it('opens after a reload with the ports its wires name, and the compiler says what is wrong', () => {
    const text = JSON.stringify({
      format: 'texgraph/1',
      nodes: [
        { id: 'noise', type: 'noise/perlin3', position: [0, 0], params: {} },
        {
          id: 'typing_c7',
          type: 'code',
          code: 'vec4 tint(float x) {\n  return vec4(x, x, x 1.0);\n}',
          position: [260, 0],
          params: {},
        },
        { id: 'output1', type: 'output/surface', position: [520, 0], params: {} },
      ],
      edges: [
        { id: 'e1', from: { node: 'noise', port: 'out' }, to: { node: 'typing_c7', port: 'x' } },
        { id: 'e2', from: { node: 'typing_c7', port: 'out' }, to: { node: 'output1', port: 'color' } },
      ],
      groups: {},
    });
    const r = readDocument(text);
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.placeholders).toEqual([]);
    const ports = nodePortsOf(r.doc, r.doc.nodes[1]);
    expect(ports.inputs.map((p) => p.name)).toEqual(['x']);
    expect(ports.outputs.map((p) => `${p.name}:${p.type}`)).toEqual(['out:vec4']);
    const out = compile(r.doc);
    expect(out.source).toBe('');
    expect(out.diagnostics.some((d) => d.severity === 'error' && d.node === 'typing_c7')).toBe(true);
  });
});
