// Autosave against an in-memory IndexedDB (fake-indexeddb): an unreadable record set aside
// survives later saves byte for byte until discarded; a write that fails (quota, an aborted
// transaction) is reported, leaves the last complete state in place, and is written on the
// next attempt; a version-1 database is upgraded without losing its saved state.
import 'fake-indexeddb/auto';
import { IDBFactory } from 'fake-indexeddb';
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import {
  Autosave,
  autosaveFailureMessage,
  recordText,
  type AutosaveStatus,
  type SavedState,
} from '../../src/app/autosave';
import type { GraphDocument } from '../../src/graph/types';

const graph = (name: string): GraphDocument => ({
  format: 'texgraph/1',
  name,
  nodes: [{ id: 'output1', type: 'output/surface', position: [0, 0], params: {} }],
  edges: [],
  groups: {},
});

const realPut = IDBObjectStore.prototype.put;

beforeEach(() => {
  // a fresh browser profile per test
  globalThis.indexedDB = new IDBFactory();
});

afterEach(() => {
  IDBObjectStore.prototype.put = realPut;
});

/** What a reload would restore (a new Autosave, as a new page has). */
function saved(_writer: Autosave): Promise<SavedState | null> {
  return new Autosave().load();
}

describe('Autosave', () => {
  it('restores the last complete save', async () => {
    const a = new Autosave();
    a.schedule({ doc: graph('one') });
    await a.flush();
    a.schedule({ doc: graph('two'), view: { x: 1, y: 2, zoom: 3 } });
    await a.flush();
    const back = await saved(a);
    expect(back?.doc.name).toBe('two');
    expect(back?.view).toEqual({ x: 1, y: 2, zoom: 3 });
    expect(a.saves).toBe(2);
  });

  it('keeps an unreadable record, byte for byte, through later saves until it is discarded', async () => {
    const a = new Autosave();
    const broken = {
      doc: {
        format: 'texgraph/1',
        nodes: [{ id: 'n', type: 'noise/perlin3', position: ['x', 0], params: {} }],
        edges: [],
        groups: {},
      },
      view: { x: 0, y: 0, zoom: 1 },
      savedAt: 1234,
    };
    const kept = await a.quarantine(broken, ['nodes[0].position[0]: expected a number']);
    const expected = JSON.stringify({ ...broken.doc, view: broken.view }, null, 2);
    expect(kept.text).toBe(expected);
    expect(kept.savedAt).toBe(1234);
    // the app then saves over the "current" state several times
    for (const name of ['a', 'b', 'c']) {
      a.schedule({ doc: graph(name) });
      await a.flush();
    }
    await a.clear();
    const later = await new Autosave().recovered();
    expect(later).toHaveLength(1);
    expect(later[0].text).toBe(expected);
    expect(later[0].problems).toEqual(['nodes[0].position[0]: expected a number']);
    await a.discard(kept.key);
    expect(await new Autosave().recovered()).toEqual([]);
  });

  it('reports a quota error, keeps the previous state, and writes the pending one on the next attempt', async () => {
    const a = new Autosave();
    a.schedule({ doc: graph('good') });
    await a.flush();
    const heard: AutosaveStatus[] = [];
    a.onStatus((s) => heard.push(s));
    IDBObjectStore.prototype.put = function () {
      throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
    };
    a.schedule({ doc: graph('too big') });
    await a.flush();
    expect(a.failures).toBe(1);
    expect(heard).toHaveLength(1);
    expect(heard[0].kind).toBe('failed');
    expect(heard[0].kind === 'failed' && heard[0].message).toBe(
      'Autosave failed: storage is full. Your graph is still open: save it to a file with Ctrl+S.',
    );
    expect((await saved(a))?.doc.name).toBe('good');
    // room again: the state that failed is written by the next flush, and the recovery is announced once
    IDBObjectStore.prototype.put = realPut;
    await a.flush();
    expect((await saved(a))?.doc.name).toBe('too big');
    expect(heard.map((s) => s.kind)).toEqual(['failed', 'saved']);
  });

  it('a newer change replaces the state that failed', async () => {
    const a = new Autosave();
    IDBObjectStore.prototype.put = function () {
      throw new DOMException('full', 'QuotaExceededError');
    };
    a.schedule({ doc: graph('first') });
    await a.flush();
    IDBObjectStore.prototype.put = realPut;
    a.schedule({ doc: graph('second') });
    await a.flush();
    expect((await saved(a))?.doc.name).toBe('second');
  });

  it('a transaction aborted after the state is written (a tab closing mid-save) leaves the previous state whole', async () => {
    const a = new Autosave();
    a.schedule({ doc: graph('complete') });
    await a.flush();
    IDBObjectStore.prototype.put = function (this: IDBObjectStore, ...args: Parameters<IDBObjectStore['put']>) {
      const req = realPut.apply(this, args);
      // the state record and the pointer are queued; the tab goes away before the commit
      if (this.name === 'meta') this.transaction.abort();
      return req;
    };
    a.schedule({ doc: graph('half') });
    await a.flush();
    expect(a.failures).toBe(1);
    IDBObjectStore.prototype.put = realPut;
    const back = await new Autosave().load();
    expect(back?.doc).toEqual(graph('complete'));
  });

  it('upgrades a version-1 database in place: its saved state still loads', async () => {
    await new Promise<void>((resolve, reject) => {
      const req = indexedDB.open('texgraph', 1);
      req.onupgradeneeded = () => {
        req.result.createObjectStore('states');
        req.result.createObjectStore('meta');
      };
      req.onsuccess = () => {
        const tx = req.result.transaction(['states', 'meta'], 'readwrite');
        tx.objectStore('states').put({ doc: graph('old'), savedAt: 1 }, 'k1');
        tx.objectStore('meta').put('k1', 'current');
        tx.oncomplete = () => {
          req.result.close();
          resolve();
        };
        tx.onerror = () => reject(tx.error);
      };
    });
    const a = new Autosave();
    expect((await a.load())?.doc.name).toBe('old');
    expect(await a.recovered()).toEqual([]);
  });
});

describe('Autosave next to an older tab', () => {
  it('does not hang while an older version holds the database open: it reports the failed write instead', async () => {
    const old = await new Promise<IDBDatabase>((resolve) => {
      const req = indexedDB.open('texgraph', 1);
      req.onupgradeneeded = () => {
        req.result.createObjectStore('states');
        req.result.createObjectStore('meta');
      };
      // the old page never closes on versionchange
      req.onsuccess = () => resolve(req.result);
    });
    const a = new Autosave();
    expect(await a.read()).toEqual({ kind: 'none' });
    const heard: AutosaveStatus[] = [];
    a.onStatus((st) => heard.push(st));
    a.schedule({ doc: graph('new') });
    await a.flush();
    expect(heard[0]?.kind === 'failed' && heard[0].message).toContain('another texgraph tab');
    old.close();
  });
});

describe('recordText', () => {
  it('folds the view into the document and falls back to the whole record', () => {
    expect(JSON.parse(recordText({ doc: { a: 1 }, view: { x: 1 } }))).toEqual({ a: 1, view: { x: 1 } });
    expect(JSON.parse(recordText({ nodoc: true }))).toEqual({ nodoc: true });
    const cyclic: Record<string, unknown> = {};
    cyclic.self = cyclic;
    expect(JSON.parse(recordText({ doc: cyclic })).reason).toMatch(/circular/i);
  });

  it('names other failures by their error', () => {
    expect(autosaveFailureMessage(new DOMException('disk I/O', 'UnknownError'))).toBe(
      'Autosave failed: the browser refused to store it (UnknownError: disk I/O). Your graph is still open: save it to a file with Ctrl+S.',
    );
  });
});
