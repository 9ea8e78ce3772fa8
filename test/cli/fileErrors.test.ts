// Each way an output can fail, with the words for its real cause: a missing folder, a file
// where a folder should be, a folder that exists but takes no new files (/proc, /sys: root
// cannot write there either), a full disk. Exit code 3 (the environment) for all. And
// inputs that cannot be read: missing, under a file, a file given as a folder (exit 1).
import { existsSync, mkdirSync, readdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { makeFolder } from '../../src/node/makeFolder';
import { folderErrorMessage, WriteError, writeErrorMessage } from '../../src/node/writeErrors';
import { uvGraph } from '../node/graphs';
import { runCli, tempDir, writeGraph } from './runCli';

let dir: string;
let good: string;
let aFile: string;
beforeAll(() => {
  dir = tempDir();
  good = writeGraph(dir, 'uv.json', uvGraph);
  aFile = join(dir, 'a-file');
  writeFileSync(aFile, 'not a folder');
  mkdirSync(join(dir, 'folder'));
});

const errno = (code: string) => Object.assign(new Error(`${code}: injected`), { code });
const onLinux = process.platform === 'linux';

describe('writeErrorMessage', () => {
  it('says the disk is full for ENOSPC and EDQUOT, whatever the folder', () => {
    expect(writeErrorMessage(join(dir, 'x.png'), errno('ENOSPC'))).toBe(
      `${join(dir, 'x.png')}: cannot write: the disk is full: free some space or write elsewhere; nothing was written under that name`,
    );
    expect(writeErrorMessage(join(dir, 'x.png'), errno('EDQUOT'))).toMatch(/disk quota is used up/);
    expect(writeErrorMessage('/dev/full', errno('ENOSPC'), true)).toMatch(
      /the disk is full.*; the output is incomplete$/,
    );
  });

  it('says a missing folder is missing, naming it', () => {
    expect(writeErrorMessage(join(dir, 'missing', 'deeper', 'x.png'), errno('ENOENT'))).toMatch(
      new RegExp(`the folder ${join(dir, 'missing', 'deeper')} does not exist: create it first`),
    );
  });

  it('names the file that stands where a folder should be', () => {
    for (const path of [join(aFile, 'x.png'), join(aFile, 'sub', 'x.png')])
      expect(writeErrorMessage(path, errno('ENOTDIR'))).toContain(`${aFile} is not a folder`);
  });

  it('for "permission denied" and "read-only" in a folder that exists, says it exists and why it refused', () => {
    const path = join(dir, 'folder', 'x.png');
    for (const code of ['EACCES', 'EPERM'])
      expect(writeErrorMessage(path, errno(code))).toContain(
        `the folder ${join(dir, 'folder')} exists but is not writable (permission denied)`,
      );
    expect(writeErrorMessage(path, errno('EROFS'))).toContain(
      `the folder ${join(dir, 'folder')} is on a read-only file system`,
    );
  });

  it('goes by what is on disk, not by the code: ENOENT in a folder that exists is no missing folder', () => {
    const message = writeErrorMessage(join(dir, 'folder', 'x.png'), errno('ENOENT'));
    expect(message).toContain(`the folder ${join(dir, 'folder')} exists but refuses new files`);
    expect(message).not.toMatch(/does not exist/);
  });

  it('says a folder given as the file is a folder', () => {
    expect(writeErrorMessage(join(dir, 'folder'), errno('EISDIR'))).toMatch(/that is a folder: give a file name/);
  });
});

describe('folderErrorMessage and makeFolder', () => {
  it('creates missing folders, and accepts one that exists', () => {
    makeFolder(join(dir, 'made', 'a', 'b'));
    makeFolder(join(dir, 'made', 'a', 'b'));
    expect(readdirSync(join(dir, 'made', 'a'))).toEqual(['b']);
  });

  it('refuses a file in the way, naming it', () => {
    expect(() => makeFolder(aFile)).toThrow(
      `cannot create the folder ${aFile}: a file of that name is in the way, not a folder`,
    );
    expect(() => makeFolder(join(aFile, 'sub', 'deeper'))).toThrow(`${aFile} is not a folder`);
    expect(() => makeFolder(aFile)).toThrow(WriteError);
  });

  it.runIf(onLinux)('ends with the reason under /proc (where mkdir -p of Node loops forever) and /sys', () => {
    expect(() => makeFolder('/proc/texgraph-out/renders')).toThrow(
      /cannot create the folder \/proc\/texgraph-out\/renders: the folder \/proc exists but refuses new folders/,
    );
    expect(() => makeFolder('/sys/texgraph-out')).toThrow(
      /the folder \/sys exists but is not writable \(permission denied\)|read-only/,
    );
  });

  it('says the disk is full for ENOSPC', () => {
    expect(folderErrorMessage(join(dir, 'new'), errno('ENOSPC'))).toBe(
      `cannot create the folder ${join(dir, 'new')}: the disk is full: free some space or write elsewhere`,
    );
  });
});

describe('texgraph commands on outputs they cannot write', { timeout: 120_000 }, () => {
  const single: [string, () => string, RegExp][] = [
    ['a missing folder', () => join(dir, 'missing', 'out.png'), /the folder .*missing does not exist: create it first/],
    ['a file used as a folder', () => join(aFile, 'out.png'), /a-file is not a folder/],
    ['a folder as the file', () => join(dir, 'folder'), /that is a folder: give a file name/],
  ];
  if (onLinux) {
    single.push([
      '/proc, which exists',
      () => '/proc/texgraph-out.png',
      /the folder \/proc exists but refuses new files/,
    ]);
    single.push([
      '/sys, read-only even to root',
      () => '/sys/texgraph-out.png',
      /the folder \/sys exists but is not writable \(permission denied\)|read-only/,
    ]);
  }

  it.each(single)(
    'render and compile -o into %s: exit 3 with the cause, nothing written',
    async (_what, target, message) => {
      for (const args of [
        ['render', good, '-o', target(), '--size', '4'],
        ['compile', good, '-o', target()],
      ]) {
        const r = await runCli(args);
        expect(r.code, args[0]).toBe(3);
        expect(r.stderr).toMatch(message);
        expect(r.stderr).not.toMatch(/internal error/);
      }
      expect(existsSync(join(dir, 'missing'))).toBe(false);
    },
  );

  it('a batch into a folder that cannot be made: exit 3 with the cause, at once', async () => {
    const cases: [string, RegExp][] = [
      [aFile, /cannot create the folder .*a-file: a file of that name is in the way/],
      [join(aFile, 'renders'), /a-file is not a folder/],
    ];
    if (onLinux) cases.push(['/proc/texgraph-renders', /the folder \/proc exists but refuses new folders/]);
    for (const [folder, message] of cases) {
      // a trailing slash makes -o the batch folder for one graph too
      const r = await runCli(['render', good, '-o', `${folder}/`, '--size', '4']);
      expect(r.code, folder).toBe(3);
      expect(r.stderr).toMatch(message);
    }
  });

  it('golden: a results folder that cannot be made is the environment (exit 3), not a failed case', async () => {
    const goldens = join(dir, 'goldens');
    mkdirSync(goldens);
    writeGraph(goldens, 'uv.json', uvGraph);
    const r = await runCli(['golden', goldens, '--results', join(aFile, 'results')]);
    expect(r.code).toBe(3);
    expect(r.stderr).toMatch(/a-file is not a folder/);
    expect(r.stderr).not.toMatch(/internal error/);
  });
});

describe('texgraph commands on inputs they cannot read', { timeout: 120_000 }, () => {
  it('a graph or points file that is missing or under a file: exit 1 saying which', async () => {
    const missing = await runCli(['compile', join(dir, 'nope.json')]);
    expect([missing.code, missing.stderr]).toEqual([
      1,
      `${join(dir, 'nope.json')}: cannot read the graph: no such file\n`,
    ]);
    const under = await runCli(['validate', join(aFile, 'g.json')]);
    expect(under.code).toBe(1);
    expect(under.stderr).toContain(`${join(aFile, 'g.json')}: cannot read the graph: a folder in its path is a file`);
    const points = await runCli(['sample', good, '--points', join(aFile, 'p.json')]);
    expect(points.code).toBe(1);
    expect(points.stderr).toContain(`${join(aFile, 'p.json')}: cannot read the points: a folder in its path is a file`);
  });

  it('golden DIR or --graphs that is missing or a file: exit 1 saying which', async () => {
    const missing = await runCli(['golden', join(dir, 'no-goldens')]);
    expect(missing.code).toBe(1);
    expect(missing.stderr).toContain(
      `${join(dir, 'no-goldens')}: no such folder (DIR is the folder holding the golden images)`,
    );
    const file = await runCli(['golden', join(dir, 'folder'), '--graphs', aFile]);
    expect(file.code).toBe(1);
    expect(file.stderr).toContain(`${aFile}: a file, not a folder (--graphs takes a folder of graph files)`);
  });
});
