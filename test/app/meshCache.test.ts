// The mesh cache against an in-memory IndexedDB (fake-indexeddb): a stored mesh's files come
// back byte for byte in a new page; an unknown hash is null; a refused write rejects and
// keeps what was stored.
import 'fake-indexeddb/auto';
import { IDBFactory } from 'fake-indexeddb';
import { beforeEach, describe, expect, it } from 'vitest';
import { MeshCache } from '../../src/app/meshCache';
import { hashMeshFiles as meshFilesHash } from '../../src/mesh/readMesh';

beforeEach(() => {
  globalThis.indexedDB = new IDBFactory();
});

const bytes = (text: string) => new TextEncoder().encode(text);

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
