/**
 * Why a file or folder could not be written, in words that match the fault. The errno
 * alone misleads: /proc answers ENOENT for a new file in a folder that exists, /sys
 * EACCES or EPERM even to root, and ENOENT at a rename can mean the folder went away
 * mid-write. So for the codes that can mean "missing", "not a folder" or "not
 * allowed", the folder is looked at (stat) and the message says what is there.
 */
import { statSync } from 'node:fs';
import { dirname } from 'node:path';
import { TexgraphError } from './TexgraphError';

/** A file or folder could not be written: the environment's fault, not the input's. */
export class WriteError extends TexgraphError {
  constructor(message: string) {
    super(message);
    this.name = 'WriteError';
  }
}

/** Whether an error is a file system error (errno code), as a full disk or a lost folder gives. */
export function isWriteError(error: unknown): boolean {
  const code = (error as NodeJS.ErrnoException | undefined)?.code;
  return typeof code === 'string' && /^E[A-Z]+$/.test(code);
}

/** What stands at `path`: a folder, something else, nothing, or what could not be looked at. */
type Found = { kind: 'folder' } | { kind: 'other' } | { kind: 'missing' } | { kind: 'unreadable'; code: string };

function look(path: string): Found {
  try {
    return statSync(path).isDirectory() ? { kind: 'folder' } : { kind: 'other' };
  } catch (e) {
    const code = (e as NodeJS.ErrnoException).code ?? '';
    return code === 'ENOENT' || code === 'ENOTDIR' ? { kind: 'missing' } : { kind: 'unreadable', code };
  }
}

/**
 * The state of the folder `dir`, looked at from the nearest thing that exists on the way
 * up: it exists; it is missing (and `at` is the nearest folder that exists); a component
 * `at` is not a folder; or `at` could not be looked into.
 */
type FolderState =
  | { kind: 'exists' }
  | { kind: 'missing'; at: string }
  | { kind: 'not-folder'; at: string }
  | { kind: 'unreadable'; at: string; code: string };

function folderState(dir: string): FolderState {
  for (let d = dir; ; d = dirname(d)) {
    const found = look(d);
    if (found.kind === 'folder') return d === dir ? { kind: 'exists' } : { kind: 'missing', at: d };
    if (found.kind === 'other') return { kind: 'not-folder', at: d };
    // stat fails so when a folder above cannot be searched
    if (found.kind === 'unreadable') return { kind: 'unreadable', at: dirname(d), code: found.code };
    if (dirname(d) === d) return { kind: 'missing', at: d };
  }
}

/** Codes whose meaning does not depend on what is on disk. */
const PLAIN: Record<string, string> = {
  ENOSPC: 'the disk is full: free some space or write elsewhere',
  EDQUOT: 'the disk quota is used up: free some space or write elsewhere',
  EFBIG: 'the file is larger than the file system allows: write a smaller image or elsewhere',
  EIO: 'the disk reported an input/output error: check the disk or write elsewhere',
  EMFILE: 'too many open files: try again',
  ENFILE: 'too many open files on this system: try again',
  ENAMETOOLONG: 'the name is too long for the file system: choose a shorter one',
};

/** Codes that can mean "missing", "not a folder" or "not allowed": decided by looking. */
const LOOKED_AT = new Set(['ENOENT', 'ENOTDIR', 'EACCES', 'EPERM', 'EROFS', 'EEXIST', 'EISDIR']);

const codeOf = (error: unknown) => (error as NodeJS.ErrnoException | undefined)?.code;
const messageOf = (error: unknown) => (error instanceof Error ? error.message : String(error));

/** Why the existing folder `folder` refused a new entry, going by the code; null when the code does not say. */
function refusal(folder: string, code: string | undefined, what: 'files' | 'folders'): string | null {
  if (code === 'EROFS') return `the folder ${folder} is on a read-only file system: choose another folder`;
  if (code === 'EACCES' || code === 'EPERM')
    return `the folder ${folder} exists but is not writable (permission denied): choose a folder you can write to`;
  // ENOENT in a folder that exists: a virtual file system such as /proc refuses new entries so.
  if (code === 'ENOENT')
    return `the folder ${folder} exists but refuses new ${what} (virtual file systems such as /proc do): choose another folder`;
  return null;
}

/**
 * Why the folder `dir` cannot take a new entry, or null when nothing found says. With
 * `parents` (mkdir -p), a missing folder is no fault: the nearest one that exists refused.
 */
function folderReason(
  dir: string,
  code: string | undefined,
  what: 'files' | 'folders',
  parents: boolean,
): string | null {
  const state = folderState(dir);
  if (state.kind === 'missing')
    return parents ? refusal(state.at, code, what) : `the folder ${dir} does not exist: create it first`;
  if (state.kind === 'not-folder') return `${state.at} is not a folder`;
  if (state.kind === 'unreadable')
    return `the folder ${state.at} cannot be looked into (${state.code === 'EACCES' || state.code === 'EPERM' ? 'permission denied' : state.code}): choose a folder you can write to`;
  return refusal(dir, code, what);
}

/** A message for a failed write: what happened to which file, and what to do. `direct`: the target was written in place (a device or pipe). */
export function writeErrorMessage(path: string, error: unknown, direct = false): string {
  const code = codeOf(error);
  let why = code ? PLAIN[code] : undefined;
  if (!why && code && LOOKED_AT.has(code)) {
    if (look(path).kind === 'folder') why = 'that is a folder: give a file name';
    else why = folderReason(dirname(path), code, 'files', false) ?? undefined;
  }
  why ??= messageOf(error);
  return `${path}: cannot write: ${why}${direct ? '; the output is incomplete' : '; nothing was written under that name'}`;
}

/** A message for a folder that could not be created. */
export function folderErrorMessage(dir: string, error: unknown): string {
  const code = codeOf(error);
  let why = code ? PLAIN[code] : undefined;
  if (!why && code && LOOKED_AT.has(code)) {
    const here = look(dir);
    if (here.kind === 'other') why = 'a file of that name is in the way, not a folder';
    else if (here.kind !== 'folder') why = folderReason(dirname(dir), code, 'folders', true) ?? undefined;
  }
  why ??= messageOf(error);
  return `cannot create the folder ${dir}: ${why}`;
}
