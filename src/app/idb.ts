/** Promise wrappers over IndexedDB (autosave and My nodes share them). */

/** Opens (and creates or upgrades with `upgrade`) a database. */
export function openDatabase(name: string, version: number, upgrade: (db: IDBDatabase) => void): Promise<IDBDatabase> {
  return new Promise((resolve, reject) => {
    const req = indexedDB.open(name, version);
    req.onupgradeneeded = () => upgrade(req.result);
    req.onsuccess = () => {
      // a newer page (another tab after an update) wants to upgrade: let it, instead of blocking it
      req.result.onversionchange = () => req.result.close();
      resolve(req.result);
    };
    req.onerror = () => reject(req.error ?? new Error(`IndexedDB database "${name}" could not be opened`));
    // an older page in another tab keeps the old version open: waiting would hang this page's start
    req.onblocked = () =>
      reject(
        new DOMException(
          `IndexedDB database "${name}" is held open by another texgraph tab of an older version: close that tab and reload`,
          'VersionError',
        ),
      );
  });
}

/** Resolves when a transaction commits; rejects with its error when it aborts or fails. */
export function transactionDone(tx: IDBTransaction): Promise<void> {
  return new Promise((resolve, reject) => {
    tx.oncomplete = () => resolve();
    tx.onabort = tx.onerror = () =>
      reject(tx.error ?? new DOMException('the IndexedDB transaction was aborted', 'AbortError'));
  });
}

/** The result of one request. */
export function requestResult<T>(req: IDBRequest<T>): Promise<T> {
  return new Promise((resolve, reject) => {
    req.onsuccess = () => resolve(req.result);
    req.onerror = () => reject(req.error ?? new Error('IndexedDB request failed'));
  });
}
