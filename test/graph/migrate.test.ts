import { describe, expect, it } from 'vitest';
import { migrate } from '../../src/graph/migrate';
import { parseDocument } from '../../src/graph/parseDocument';
import { fakeResolver } from './fakeResolver';

/** A texgraph/0 file as the old version wrote it (see legacyV0.ts). */
const legacy = {
  format: 'texgraph/0',
  name: 'marble',
  nodes: {
    pos: { type: 'input/position', pos: { x: 0, y: 10 } },
    noise: {
      type: 'noise/perlin3',
      label: 'Base noise',
      color: '#336699',
      pos: { x: 200, y: 10 },
      inputs: { scale: 4 },
    },
    out: { type: 'output/surface', pos: { x: 400, y: 10 } },
  },
  edges: [
    ['pos', 'out', 'noise', 'p'],
    ['noise', 'out', 'out', 'displacement'],
  ],
  view: { x: 5, y: 6, zoom: 1.5 },
};

describe('migrate', () => {
  it('converts texgraph/0 to texgraph/1', () => {
    const r = parseDocument(JSON.stringify(legacy), { resolvePorts: fakeResolver });
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.doc).toEqual({
      format: 'texgraph/1',
      name: 'marble',
      nodes: [
        { id: 'pos', type: 'input/position', position: [0, 10], params: {} },
        {
          id: 'noise',
          type: 'noise/perlin3',
          label: 'Base noise',
          color: '#336699',
          position: [200, 10],
          params: { scale: 4 },
        },
        { id: 'out', type: 'output/surface', position: [400, 10], params: {} },
      ],
      edges: [
        { id: 'e1', from: { node: 'pos', port: 'out' }, to: { node: 'noise', port: 'p' } },
        { id: 'e2', from: { node: 'noise', port: 'out' }, to: { node: 'out', port: 'displacement' } },
      ],
      groups: {},
      view: { x: 5, y: 6, zoom: 1.5 },
    });
    expect(r.diagnostics).toEqual([expect.objectContaining({ severity: 'warning', code: 'migrated' })]);
  });

  it('reports problems of a texgraph/0 file with paths into that file', () => {
    const r = parseDocument({
      ...legacy,
      nodes: { ...legacy.nodes, noise: { type: 'noise/perlin3', pos: { x: 'a', y: 0 } } },
      edges: [['pos', 'out', 'noise']],
    });
    expect(r.ok).toBe(false);
    expect(r.diagnostics.map((d) => d.jsonPath)).toEqual([
      ['nodes', 'noise', 'pos', 'x'],
      ['edges', 0, 3],
    ]);
    expect(r.diagnostics[0].message).toBe('nodes.noise.pos.x: expected a number, got "a"');
  });

  it('runs the texgraph/1 checks on the migrated document', () => {
    const r = parseDocument({ ...legacy, edges: [['pos', 'out', 'ghost', 'p']] }, { resolvePorts: fakeResolver });
    expect(r.ok).toBe(false);
    expect(r.diagnostics.filter((d) => d.severity === 'error').map((d) => d.code)).toEqual(['missing-node']);
  });

  it('leaves current documents alone', () => {
    const raw = { format: 'texgraph/1', nodes: [] };
    expect(migrate(raw)).toEqual({ ok: true, value: raw, diagnostics: [] });
  });

  it('refuses a newer format with advice to update', () => {
    const r = parseDocument('{"format": "texgraph/2", "nodes": []}');
    expect(r.ok).toBe(false);
    expect(r.diagnostics).toEqual([
      expect.objectContaining({
        code: 'format-newer',
        jsonPath: ['format'],
        message:
          'format: this file is texgraph/2, newer than this version of texgraph (texgraph/1): update texgraph to open it',
      }),
    ]);
  });

  it('refuses a document without a format', () => {
    const r = parseDocument({ nodes: [] });
    expect(r.diagnostics).toEqual([expect.objectContaining({ code: 'format-missing' })]);
    expect(r.diagnostics[0].message).toContain('"format": "texgraph/1"');
  });

  it('refuses formats it does not know', () => {
    for (const format of ['shadergraph/1', 'texgraph/1.5', 'texgraph/', 42, 'texgraph/01']) {
      const r = parseDocument({ format, nodes: [] });
      expect(r.ok).toBe(false);
      expect(r.diagnostics[0].code).toBe('format-unknown');
      expect(r.diagnostics[0].jsonPath).toEqual(['format']);
    }
  });
});

describe('migrate: hostile keys', () => {
  it('reports __proto__ node ids in a texgraph/0 file instead of dropping them', () => {
    const text = '{"format":"texgraph/0","nodes":{"__proto__":{"type":"output/surface","pos":{"x":0,"y":0}}}}';
    const r = parseDocument(text);
    expect(r.ok).toBe(false);
    expect(r.diagnostics.filter((d) => d.code === 'reserved-key').map((d) => d.jsonPath)).toEqual([
      ['nodes', '__proto__'],
    ]);
  });
});
