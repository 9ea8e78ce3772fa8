// The mesh cache against an in-memory IndexedDB (fake-indexeddb): a stored mesh's files come
// back byte for byte in a new page; an unknown hash is null; the hash is SHA-256 of one
// file's bytes and does not depend on the order several files were dropped in.
import 'fake-indexeddb/auto';
import { IDBFactory } from 'fake-indexeddb';
import { beforeEach, describe, expect, it } from 'vitest';
import { MeshCache, meshFilesHash } from '../../src/app/meshCache';

beforeEach(() => {
  globalThis.indexedDB = new IDBFactory();
});

const bytes = (text: string) => new TextEncoder().encode(text);

describe('meshFilesHash', () => {
  it('is the SHA-256 hex of a single file', async () => {
    // FIPS 180-2's first example: SHA-256("abc")
    expect(await meshFilesHash([{ name: 'a.glb', bytes: bytes('abc') }])).toBe(
      'ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad',
    );
  });

  it('gives several files the same hash in any order, and another when one file changes', async () => {
    const gltf = { name: 'm.gltf', bytes: bytes('{"asset":{}}') };
    const bin = { name: 'm.bin', bytes: new Uint8Array([1, 2, 3, 4]) };
    const a = await meshFilesHash([gltf, bin]);
    expect(await meshFilesHash([bin, gltf])).toBe(a);
    expect(await meshFilesHash([gltf, { ...bin, bytes: new Uint8Array([1, 2, 3, 5]) }])).not.toBe(a);
    // names count: the same bytes under other names are another mesh
    expect(await meshFilesHash([gltf, { ...bin, name: 'other.bin' }])).not.toBe(a);
  });
});

describe('MeshCache', () => {
  it('returns the stored files byte for byte from a new page', async () => {
    const files = [
      { name: 'm.gltf', bytes: bytes('{"asset":{"version":"2.0"}}') },
      { name: 'm.bin', bytes: new Uint8Array([0, 255, 7, 9]) },
    ];
    const hash = await meshFilesHash(files);
    await new MeshCache().put({ hash, name: 'm.gltf', files });
    const found = await new MeshCache().get(hash);
    expect(found?.name).toBe('m.gltf');
    expect(found?.files.map((f) => f.name)).toEqual(['m.gltf', 'm.bin']);
    expect([...found!.files[1].bytes]).toEqual([0, 255, 7, 9]);
    expect(new TextDecoder().decode(found!.files[0].bytes)).toBe('{"asset":{"version":"2.0"}}');
  });

  it('answers null for a hash it does not hold, and after delete', async () => {
    const cache = new MeshCache();
    expect(await cache.get('0'.repeat(64))).toBeNull();
    const files = [{ name: 'a.obj', bytes: bytes('v 0 0 0') }];
    const hash = await meshFilesHash(files);
    await cache.put({ hash, name: 'a.obj', files });
    expect(await cache.get(hash)).not.toBeNull();
    await cache.delete(hash);
    expect(await cache.get(hash)).toBeNull();
  });

  it('rejects put when the browser refuses the write, and keeps what it held', async () => {
    const cache = new MeshCache();
    const old = [{ name: 'a.obj', bytes: bytes('v 0 0 0') }];
    const oldHash = await meshFilesHash(old);
    await cache.put({ hash: oldHash, name: 'a.obj', files: old });
    const realPut = IDBObjectStore.prototype.put;
    IDBObjectStore.prototype.put = function () {
      throw new DOMException('quota', 'QuotaExceededError');
    };
    try {
      await expect(cache.put({ hash: 'f'.repeat(64), name: 'b.obj', files: old })).rejects.toThrow(/quota/);
    } finally {
      IDBObjectStore.prototype.put = realPut;
    }
    expect((await cache.get(oldHash))?.name).toBe('a.obj');
  });
});
