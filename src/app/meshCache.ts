/**
 * The user's meshes, kept in IndexedDB by hash: a document names its mesh by the SHA-256 of
 * its files (graph/types.ts, `mesh`), never holds the bytes, so autosave text and share links
 * stay small; a reload finds the files here and reads them again. A database of its own, so
 * the autosave's schema never changes for it.
 */
import { openDatabase, requestResult, transactionDone } from './idb';

const DB_NAME = 'texgraph-meshes';
const STORE = 'meshes';

/** One file of a mesh as the user gave it (a .glb, or a .gltf and the files it names). */
export interface CachedMeshFile {
  readonly name: string;
  readonly bytes: Uint8Array;
}

/** What the cache holds for one mesh. */
export interface CachedMesh {
  readonly hash: string;
  /** The mesh's name (its main file's). */
  readonly name: string;
  readonly files: readonly CachedMeshFile[];
  /** When it was last stored (ms since the epoch). */
  readonly savedAt: number;
}

/**
 * The SHA-256 hex of a mesh's files: one file's bytes as they are; several files in name
 * order, each as its name, a zero byte, its length and its bytes, so the same set of files
 * dropped in any order gives the same hash.
 */
export async function meshFilesHash(files: readonly CachedMeshFile[]): Promise<string> {
  let data: Uint8Array;
  if (files.length === 1) data = files[0].bytes;
  else {
    const sorted = [...files].sort((a, b) => (a.name < b.name ? -1 : a.name > b.name ? 1 : 0));
    const encoder = new TextEncoder();
    const parts: Uint8Array[] = [];
    for (const f of sorted) {
      const size = new Uint8Array(8);
      new DataView(size.buffer).setBigUint64(0, BigInt(f.bytes.length));
      parts.push(encoder.encode(f.name), new Uint8Array([0]), size, f.bytes);
    }
    data = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
    let at = 0;
    for (const p of parts) data.set(p, (at += p.length) - p.length);
  }
  const digest = await crypto.subtle.digest('SHA-256', data as BufferSource);
  return [...new Uint8Array(digest)].map((b) => b.toString(16).padStart(2, '0')).join('');
}

/** The meshes of one browser profile. */
export class MeshCache {
  private db: Promise<IDBDatabase> | null = null;

  private database(): Promise<IDBDatabase> {
    this.db ??= openDatabase(DB_NAME, 1, (db) => {
      if (!db.objectStoreNames.contains(STORE)) db.createObjectStore(STORE, { keyPath: 'hash' });
    });
    // a failed open is tried again on the next call
    this.db.catch(() => (this.db = null));
    return this.db;
  }

  /** Stores a mesh's files under their hash; rejects when the browser refuses (a full disk, private mode). */
  async put(mesh: Omit<CachedMesh, 'savedAt'>): Promise<void> {
    const db = await this.database();
    const tx = db.transaction(STORE, 'readwrite');
    const record: CachedMesh = {
      hash: mesh.hash,
      name: mesh.name,
      files: mesh.files.map((f) => ({ name: f.name, bytes: f.bytes })),
      savedAt: Date.now(),
    };
    tx.objectStore(STORE).put(record);
    await transactionDone(tx);
  }

  /** The mesh stored under `hash`, or null when this browser has none (or cannot read its store). */
  async get(hash: string): Promise<CachedMesh | null> {
    try {
      const db = await this.database();
      const tx = db.transaction(STORE, 'readonly');
      const found = (await requestResult(tx.objectStore(STORE).get(hash))) as CachedMesh | undefined;
      return found && Array.isArray(found.files) ? found : null;
    } catch {
      return null;
    }
  }

  /** Forgets a mesh. */
  async delete(hash: string): Promise<void> {
    const db = await this.database();
    const tx = db.transaction(STORE, 'readwrite');
    tx.objectStore(STORE).delete(hash);
    await transactionDone(tx);
  }
}
