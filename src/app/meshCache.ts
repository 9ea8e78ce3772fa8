/**
 * The user's meshes, kept in IndexedDB by hash: a document names its mesh by the SHA-256 of
 * its files (graph/types.ts `mesh`, hashMeshFiles in mesh/readMesh.ts), never holds the
 * bytes, so autosave text and share links stay small; a reload finds the files here and
 * reads them again. A database of its own, so the autosave's schema never changes for it.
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
