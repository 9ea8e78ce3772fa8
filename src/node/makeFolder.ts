/**
 * mkdir -p that ends. Node's mkdir with { recursive: true } loops forever where mkdir
 * answers ENOENT in a folder that exists (/proc does): it creates the parent, which
 * exists, and tries again. Here each missing folder is created once, top down.
 */
import { mkdirSync, statSync } from 'node:fs';
import { dirname } from 'node:path';
import { folderErrorMessage, WriteError } from './writeErrors';

/** true for a folder, false for anything else, null when nothing is there (or it cannot be looked at: mkdir then says why). */
function isFolder(path: string): boolean | null {
  try {
    return statSync(path).isDirectory();
  } catch {
    return null;
  }
}

/** Creates `path` and any missing folders above it; an existing folder is fine. Throws a WriteError saying why it cannot. */
export function makeFolder(path: string): void {
  // "out/" names the folder out: stat and mkdir of "file/" would say ENOTDIR, not EEXIST
  const dir = path.length > 1 ? path.replace(/[\\/]+$/, '') || path : path;
  const missing: string[] = [];
  for (let d = dir; ; d = dirname(d)) {
    const folder = isFolder(d);
    if (folder === true) break;
    if (folder === false)
      throw new WriteError(
        folderErrorMessage(dir, Object.assign(new Error(`${d} is not a folder`), { code: 'ENOTDIR' })),
      );
    missing.push(d);
    if (dirname(d) === d) break;
  }
  for (const d of missing.reverse()) {
    try {
      mkdirSync(d);
    } catch (e) {
      // made meanwhile by another process: fine
      if ((e as NodeJS.ErrnoException).code === 'EEXIST' && isFolder(d)) continue;
      throw new WriteError(folderErrorMessage(dir, e));
    }
  }
}
