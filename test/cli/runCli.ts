/** Runs the texgraph command for tests: spawned from source (as a user runs it) or in-process. */
import { spawnSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { PassThrough, Readable } from 'node:stream';
import { main } from '../../src/cli/main';
import type { GraphDocument } from '../../src/graph/types';

/** What a run produced. */
export interface CliRun {
  readonly code: number | null;
  readonly stdout: string;
  readonly stderr: string;
}

/** Spawns `node src/cli/texgraph.ts ARGS` (through tsx) with `input` on stdin. */
export function spawnCli(args: readonly string[], input = ''): CliRun {
  const run = spawnSync(process.execPath, ['--no-deprecation', '--import', 'tsx', 'src/cli/texgraph.ts', ...args], {
    input,
    encoding: 'utf8',
    timeout: 60_000,
  });
  return { code: run.status, stdout: run.stdout, stderr: run.stderr };
}

/** Runs main() in this process with captured streams. */
export async function runCli(args: readonly string[], input = ''): Promise<CliRun> {
  const stdout = new PassThrough();
  const stderr = new PassThrough();
  const out: string[] = [];
  const err: string[] = [];
  stdout.on('data', (b: Buffer) => out.push(b.toString()));
  stderr.on('data', (b: Buffer) => err.push(b.toString()));
  const code = await main(args, { stdout, stderr, stdin: Readable.from([Buffer.from(input)]) });
  return { code, stdout: out.join(''), stderr: err.join('') };
}

/** A fresh temporary folder. */
export function tempDir(): string {
  return mkdtempSync(join(tmpdir(), 'texgraph-cli-'));
}

/** Writes a document (or raw text) to `dir/name` and returns the path. */
export function writeGraph(dir: string, name: string, doc: GraphDocument | string): string {
  const path = join(dir, name);
  writeFileSync(path, typeof doc === 'string' ? doc : JSON.stringify(doc, null, 2));
  return path;
}
