/**
 * Output files that are whole or absent: data goes to a temporary file next to the
 * target and is renamed over it only once everything is written and flushed, and the
 * temporary file is deleted on any failure. So a full disk, a render error or an
 * interrupted write never leaves a partial file under the name a user asked for (an
 * older file of that name stays as it was). A target that exists and is not a regular
 * file (a pipe, /dev/stdout, /dev/full) is written directly: there is nothing to keep
 * whole, and renaming over a device would replace it.
 */
import { createWriteStream, type WriteStream } from 'node:fs';
import { open, rename, stat, unlink } from 'node:fs/promises';
import { basename, dirname, join } from 'node:path';
import { WriteError, writeErrorMessage } from './writeErrors';

/** An output being written: write to `stream`, then commit() or abort(). */
export interface AtomicOutput {
  readonly stream: WriteStream;
  /** True when the target is written in place (a device or pipe), so a failure can leave part of it. */
  readonly direct: boolean;
  /** Waits for the stream to finish, flushes it to disk and gives it the target name. */
  commit(): Promise<void>;
  /** Stops writing and deletes what was written (the target is left as it was). */
  abort(): Promise<void>;
}

async function isSpecial(path: string): Promise<boolean> {
  try {
    const s = await stat(path);
    return !s.isFile() && !s.isDirectory();
  } catch {
    return false;
  }
}

/** Opens an atomic output for `path`; rejects with a WriteError (see writeErrors.ts) when it cannot be created. */
export async function openAtomicOutput(path: string): Promise<AtomicOutput> {
  const direct = await isSpecial(path);
  const temp = direct
    ? path
    : join(dirname(path), `.${basename(path)}.${process.pid}.${Math.random().toString(36).slice(2, 8)}.partial`);
  const stream = createWriteStream(temp, { flags: direct ? 'w' : 'wx' });
  let failure: unknown = null;
  stream.on('error', (e) => (failure ??= e));
  await new Promise<void>((resolve, reject) => {
    stream.once('open', () => resolve());
    stream.once('error', (e) => reject(new WriteError(writeErrorMessage(path, e, direct))));
  });
  const removeTemp = async () => {
    if (!direct) await unlink(temp).catch(() => undefined);
  };
  return {
    stream,
    direct,
    async commit() {
      try {
        if (failure) throw failure;
        await new Promise<void>((resolve, reject) => {
          if (stream.closed) return failure ? reject(failure) : resolve();
          stream.once('close', () => (failure ? reject(failure) : resolve()));
          stream.once('error', reject);
          if (!stream.writableEnded) stream.end();
        });
        if (!direct) {
          // Flushed before the rename: a crash just after it must not leave an empty file under the name.
          const handle = await open(temp, 'r+');
          try {
            await handle.sync();
          } finally {
            await handle.close();
          }
          await rename(temp, path);
        }
      } catch (e) {
        await removeTemp();
        throw new WriteError(writeErrorMessage(path, e, direct));
      }
    },
    async abort() {
      stream.destroy();
      await new Promise<void>((resolve) => (stream.closed ? resolve() : stream.once('close', () => resolve())));
      await removeTemp();
    },
  };
}

/** Writes `data` to `path` whole or not at all (see the file comment). */
export async function writeFileAtomic(path: string, data: string | Uint8Array): Promise<void> {
  const out = await openAtomicOutput(path);
  try {
    await new Promise<void>((resolve, reject) => {
      out.stream.write(data, (e) => (e ? reject(e) : resolve()));
    });
  } catch (e) {
    await out.abort();
    throw new WriteError(writeErrorMessage(path, e, out.direct));
  }
  await out.commit();
}
