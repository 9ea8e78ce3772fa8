// A document's mesh reference through what the app keeps and sends: the autosave (a reload
// reads it back as the app does, with readDocument) and a share link carry the name, hash and
// texture transform, and only them: the mesh's bytes stay in the mesh cache.
import 'fake-indexeddb/auto';
import { IDBFactory } from 'fake-indexeddb';
import { beforeEach, describe, expect, it } from 'vitest';
import { Autosave } from '../../src/app/autosave';
import { MeshCache } from '../../src/app/meshCache';
import { readDocument } from '../../src/app/readDocument';
import { decodeShareHash, encodeShareHash } from '../../src/app/shareLink';
import type { GraphDocument } from '../../src/graph/types';

beforeEach(() => {
  globalThis.indexedDB = new IDBFactory();
});

const HASH = 'ab'.repeat(32);
const doc: GraphDocument = {
  format: 'texgraph/1',
  name: 'on a statue',
  nodes: [{ id: 'output1', type: 'output/surface', position: [0, 0], params: {} }],
  edges: [],
  groups: {},
  mesh: { name: 'statue.glb', hash: HASH, transform: { offset: [0.5, 0, -1], scale: 2, rotation: [0, 45, 0] } },
};

describe('the mesh reference', () => {
  it('comes back from the autosave as it was saved', async () => {
    const a = new Autosave();
    a.schedule({ doc });
    await a.flush();
    const saved = await new Autosave().load();
    const read = readDocument(saved!.doc);
    expect(read.ok && read.doc.mesh).toEqual(doc.mesh);
  });

  it('travels in a share link without the bytes the cache holds', async () => {
    // a mesh of 200 kB in the cache: the link must not grow with it
    const bytes = new Uint8Array(200_000).map((_, i) => (i * 7919) % 251);
    await new MeshCache().put({ hash: HASH, name: 'statue.glb', files: [{ name: 'statue.glb', bytes }] });
    const hash = await encodeShareHash(doc);
    expect(hash.length).toBeLessThan(1000);
    const read = readDocument(await decodeShareHash(hash));
    expect(read.ok && read.doc.mesh).toEqual(doc.mesh);
  });

  it('is refused with its JSON path when the hash is not a SHA-256', () => {
    const read = readDocument({ ...doc, mesh: { name: 'statue.glb', hash: 'not-a-hash' } });
    expect(read.ok).toBe(false);
    expect(JSON.stringify(read.diagnostics)).toMatch(/mesh/);
  });
});
