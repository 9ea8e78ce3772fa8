/**
 * Autosave to IndexedDB. Each save writes the new state under a fresh key and flips the
 * "current" pointer to it in the same transaction (then drops the old record), so a
 * crash or a closed tab mid-save leaves either the old state or the new one, never half.
 *
 * A saved state that no longer opens is never overwritten by the next save: `quarantine`
 * first copies it into a store of its own ("recovered") that saves never touch, where it
 * stays, downloadable, until the user discards it. A failed write (a full disk, a broken
 * database) is reported to `onStatus` and the state is written again on the next change.
 */
import type { GraphDocument, ViewState } from '../graph/types';
import { openDatabase, requestResult, transactionDone } from './idb';

/** What a reload restores. */
export interface SavedState {
  readonly doc: GraphDocument;
  readonly view?: ViewState;
  readonly savedAt: number;
  /** The graph came from elsewhere and its code nodes have not run yet: a reload keeps holding them back. */
  readonly codeHeld?: boolean;
}

/** An autosaved record that did not open, kept as text so every download gives the same bytes. */
export interface RecoveredRecord {
  readonly key: string;
  /** The record's document (with its view) as JSON text: a .texgraph.json file. */
  readonly text: string;
  /** Why it did not open: one line per problem, each with its JSON path. */
  readonly problems: readonly string[];
  /** When it was autosaved, when known, and when it was set aside (ms since the epoch). */
  readonly savedAt?: number;
  readonly recoveredAt: number;
  /** Why it was set aside: it did not open (the default), or a shared link opened in its place. */
  readonly reason?: 'unreadable' | 'replaced';
}

/** What the last write did: 'failed' carries a message for the user. */
export type AutosaveStatus =
  { readonly kind: 'saved' } | { readonly kind: 'failed'; readonly message: string; readonly error: unknown };

/** What `load` found: nothing, a record (unchecked: it may be anything), or a database that cannot be read. */
export type LoadResult =
  | { readonly kind: 'none' }
  | { readonly kind: 'record'; readonly value: unknown }
  | { readonly kind: 'unreadable'; readonly message: string };

const DB_NAME = 'texgraph';
/** Version 2 adds the "recovered" store (version 1 databases are upgraded in place). */
const DB_VERSION = 2;

function upgrade(db: IDBDatabase): void {
  for (const name of ['states', 'meta', 'recovered'])
    if (!db.objectStoreNames.contains(name)) db.createObjectStore(name);
}

/** The message shown when a write fails. */
export function autosaveFailureMessage(error: unknown): string {
  const name = error instanceof DOMException || error instanceof Error ? error.name : '';
  const what =
    name === 'QuotaExceededError'
      ? 'storage is full'
      : `the browser refused to store it (${error instanceof Error || error instanceof DOMException ? `${error.name}: ${error.message}` : String(error)})`;
  return `Autosave failed: ${what}. Your graph is still open: save it to a file with Ctrl+S.`;
}

/** The JSON text of an unreadable record's document (its view folded in), or of the whole record when it has no document. */
export function recordText(record: unknown): string {
  try {
    const r = record as { doc?: unknown; view?: unknown } | null;
    const doc = r && typeof r === 'object' && 'doc' in r ? r.doc : record;
    const value =
      doc && typeof doc === 'object' && !Array.isArray(doc) && r?.view !== undefined && !('view' in doc)
        ? { ...doc, view: r.view }
        : doc;
    return JSON.stringify(value, null, 2) ?? String(value);
  } catch (e) {
    // structured clones can hold what JSON cannot (BigInt, cycles): keep what can be said
    return JSON.stringify({ unreadable: String(record), reason: e instanceof Error ? e.message : String(e) }, null, 2);
  }
}

/** The autosave store of one browser profile. */
export class Autosave {
  private db: Promise<IDBDatabase> | null = null;
  private seq = 0;
  private timer: ReturnType<typeof setTimeout> | null = null;
  private pending: SavedState | null = null;
  private writing: Promise<void> = Promise.resolve();
  private failing = false;
  private readonly listeners = new Set<(status: AutosaveStatus) => void>();
  /** While true nothing is written (a record that could not be set aside must not be overwritten). */
  paused = false;
  /** Saves completed and writes that failed (tests wait on them). */
  saves = 0;
  failures = 0;

  private database(): Promise<IDBDatabase> {
    if (this.db) return this.db;
    const db = openDatabase(DB_NAME, DB_VERSION, upgrade);
    // a failed open is tried again next time (the disk may have room again); a blocked one is not:
    // a second request would queue behind the first and never answer (a reload is the way out)
    db.catch((e: unknown) => {
      if (!(e instanceof DOMException && e.name === 'VersionError')) this.db = null;
    });
    this.db = db;
    return db;
  }

  /** Hears the outcome of writes: 'failed' on every failure, 'saved' on the first success after one. */
  onStatus(listener: (status: AutosaveStatus) => void): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  /** The last saved state, or null when there is none (or IndexedDB is unavailable). */
  async load(): Promise<SavedState | null> {
    const r = await this.read();
    return r.kind === 'record' ? (r.value as SavedState) : null;
  }

  /** The current record as stored, unchecked. */
  async read(): Promise<LoadResult> {
    let db: IDBDatabase;
    try {
      db = await this.database();
    } catch {
      return { kind: 'none' }; // no IndexedDB (private mode): nothing was ever saved here
    }
    try {
      const tx = db.transaction(['meta', 'states'], 'readonly');
      const key = await requestResult(tx.objectStore('meta').get('current'));
      if (key === undefined) return { kind: 'none' };
      const value: unknown = await requestResult(tx.objectStore('states').get(key as IDBValidKey));
      return value === undefined ? { kind: 'none' } : { kind: 'record', value };
    } catch (e) {
      return { kind: 'unreadable', message: e instanceof Error ? `${e.name}: ${e.message}` : String(e) };
    }
  }

  /** Sets a record aside where saves never write; resolves once it is stored (before any new save may run). */
  async quarantine(
    record: unknown,
    problems: readonly string[],
    reason: RecoveredRecord['reason'] = 'unreadable',
  ): Promise<RecoveredRecord> {
    const savedAt = (record as { savedAt?: unknown } | null)?.savedAt;
    const kept: RecoveredRecord = {
      key: `r${Date.now().toString(36)}-${(this.seq++).toString(36)}`,
      text: recordText(record),
      problems,
      ...(typeof savedAt === 'number' ? { savedAt } : {}),
      recoveredAt: Date.now(),
      reason,
    };
    const db = await this.database();
    const tx = db.transaction('recovered', 'readwrite');
    tx.objectStore('recovered').put(kept, kept.key);
    await transactionDone(tx);
    return kept;
  }

  /** Every record set aside, oldest first. */
  async recovered(): Promise<RecoveredRecord[]> {
    try {
      const db = await this.database();
      const all = await requestResult(db.transaction('recovered', 'readonly').objectStore('recovered').getAll());
      return (all as RecoveredRecord[]).sort((a, b) => a.recoveredAt - b.recoveredAt);
    } catch {
      return [];
    }
  }

  /** Forgets a record set aside (the user downloaded it or does not want it). */
  async discard(key: string): Promise<void> {
    const db = await this.database();
    const tx = db.transaction('recovered', 'readwrite');
    tx.objectStore('recovered').delete(key);
    await transactionDone(tx);
  }

  /** Saves soon (changes in a burst are written once). */
  schedule(state: Omit<SavedState, 'savedAt'>, delayMs = 250): void {
    this.pending = { ...state, savedAt: Date.now() };
    if (this.timer) clearTimeout(this.timer);
    this.timer = setTimeout(() => void this.flush(), delayMs);
  }

  /** Writes the pending state now (resolves when written or failed; failures go to onStatus). */
  flush(): Promise<void> {
    if (this.timer) clearTimeout(this.timer);
    this.timer = null;
    if (this.paused) return this.writing;
    const state = this.pending;
    this.pending = null;
    if (!state) return this.writing;
    this.writing = this.writing
      .then(() => this.write(state))
      .then(
        () => this.succeeded(),
        (error: unknown) => this.failed(state, error),
      );
    return this.writing;
  }

  private succeeded(): void {
    this.saves++;
    if (!this.failing) return;
    this.failing = false;
    this.emit({ kind: 'saved' });
  }

  private failed(state: SavedState, error: unknown): void {
    this.failures++;
    this.failing = true;
    // kept for the next attempt, unless a newer state is already waiting
    this.pending ??= state;
    this.emit({ kind: 'failed', message: autosaveFailureMessage(error), error });
  }

  private emit(status: AutosaveStatus): void {
    for (const l of [...this.listeners]) l(status);
  }

  private async write(state: SavedState): Promise<void> {
    const db = await this.database();
    const tx = db.transaction(['meta', 'states'], 'readwrite');
    const committed = transactionDone(tx);
    // an abort rejects `committed` before anyone awaits it
    committed.catch(() => undefined);
    try {
      const meta = tx.objectStore('meta');
      const states = tx.objectStore('states');
      const old = await requestResult(meta.get('current'));
      const key = `s${Date.now().toString(36)}-${(this.seq++).toString(36)}`;
      states.put(state, key);
      meta.put(key, 'current');
      if (old !== undefined && old !== key) states.delete(old as IDBValidKey);
    } catch (e) {
      // a put that throws (quota, a value that cannot be cloned): nothing of this save may commit
      try {
        tx.abort();
      } catch {
        // already finished
      }
      throw e;
    }
    await committed;
  }

  /** Forgets everything saved (File > New keeps working; tests start clean); records set aside stay. */
  async clear(): Promise<void> {
    const db = await this.database();
    const tx = db.transaction(['meta', 'states'], 'readwrite');
    tx.objectStore('meta').clear();
    tx.objectStore('states').clear();
    await transactionDone(tx);
  }
}
