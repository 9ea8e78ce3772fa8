/**
 * Validates GLSL ES with the Khronos reference compiler (glslangValidator, Debian package
 * glslang-tools): `glslangValidator --stdin -S <stage>`, exit 2 on errors. No -V/-G: those
 * compile for Vulkan/OpenGL SPIR-V and reject plain `#version 300 es` shaders.
 */
import { execFile, spawnSync } from 'node:child_process';
import { mkdtemp, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

/** One error from the validator's log. */
export interface GlslError {
  /** 1-based source line, 0 when the message names none. */
  readonly line: number;
  readonly message: string;
}

export interface GlslValidation {
  readonly ok: boolean;
  /** The validator's full output. */
  readonly log: string;
  readonly errors: readonly GlslError[];
}

/** Shader stage as glslangValidator names it. */
export type GlslStage = 'frag' | 'vert';

/** Runs glslangValidator on `source`. Throws (with how to install it) when the tool is missing. */
export function validateGlsl(source: string, stage: GlslStage = 'frag'): GlslValidation {
  const run = spawnSync('glslangValidator', ['--stdin', '-S', stage], {
    input: source,
    encoding: 'utf8',
    maxBuffer: 64 * 1024 * 1024,
  });
  if (run.error) {
    throw new Error(
      `cannot run glslangValidator (${run.error.message}); install it with: sudo apt-get install glslang-tools`,
    );
  }
  const log = `${run.stdout ?? ''}${run.stderr ?? ''}`;
  const errors = parseGlslangLog(log);
  const ok = run.status === 0;
  if (!ok && errors.length === 0)
    return {
      ok,
      log,
      errors: [{ line: 0, message: log.trim() || `glslangValidator exited with status ${run.status}` }],
    };
  return { ok, log, errors };
}

/** The ERROR lines of a glslang log ("ERROR: 0:57: 'x' : undeclared identifier"). */
export function parseGlslangLog(log: string): GlslError[] {
  const errors: GlslError[] = [];
  for (const line of log.split('\n')) {
    const located = /^ERROR:\s*\d+:(\d+):\s*(.*)$/.exec(line);
    if (located) {
      const message = located[2].trim();
      if (message !== "'' : compilation terminated") errors.push({ line: Number(located[1]), message });
      continue;
    }
    const bare = /^ERROR:\s*(.*)$/.exec(line);
    if (bare && !/compilation errors?\.|No code generated/.test(bare[1]))
      errors.push({ line: 0, message: bare[1].trim() });
  }
  return errors;
}

/** One shader of a batch. */
export interface GlslSource {
  readonly source: string;
  readonly stage?: GlslStage;
}

/** Options of validateGlslBatch. */
export interface GlslBatchOptions {
  /** Shaders per glslangValidator process (default 200). */
  readonly perProcess?: number;
  /** Processes run at once (default 2). */
  readonly parallel?: number;
}

/**
 * Validates many shaders with few glslangValidator processes: each process is given many
 * files (without -l it compiles each one on its own and prints every file's name before
 * that file's messages), which costs a fraction of one process per shader. Results are
 * in input order and equal validateGlsl's; a shader whose section is missing from a log
 * (the validator crashed part-way) is validated on its own.
 */
export async function validateGlslBatch(
  shaders: readonly GlslSource[],
  options: GlslBatchOptions = {},
): Promise<GlslValidation[]> {
  const results = new Array<GlslValidation | undefined>(shaders.length);
  if (shaders.length === 0) return [];
  const dir = await mkdtemp(join(tmpdir(), 'texgraph-glslang-'));
  try {
    const paths = shaders.map((s, i) => join(dir, `s${i}.${s.stage ?? 'frag'}`));
    const per = Math.max(1, options.perProcess ?? 200);
    const chunks: number[][] = [];
    for (let i = 0; i < shaders.length; i += per)
      chunks.push(Array.from({ length: Math.min(per, shaders.length - i) }, (_, k) => i + k));
    let next = 0;
    const worker = async () => {
      while (next < chunks.length) {
        const chunk = chunks[next++];
        // A chunk's files exist only while it is checked: tens of thousands at once would exhaust file descriptors and disk.
        await Promise.all(chunk.map((i) => writeFile(paths[i], shaders[i].source)));
        const log = await runValidator(chunk.map((i) => paths[i]));
        await Promise.all(chunk.map((i) => rm(paths[i], { force: true })));
        const sections = splitSections(
          log,
          chunk.map((i) => paths[i]),
        );
        chunk.forEach((i, k) => {
          const section = sections[k];
          if (section === null) return;
          const errors = parseGlslangLog(section);
          const ok = errors.length === 0 && !/^ERROR:/m.test(section);
          results[i] = {
            ok,
            log: section,
            errors: ok || errors.length ? errors : [{ line: 0, message: section.trim() }],
          };
        });
      }
    };
    await Promise.all(Array.from({ length: Math.max(1, Math.min(options.parallel ?? 2, chunks.length)) }, worker));
  } finally {
    await rm(dir, { recursive: true, force: true });
  }
  return results.map((r, i) => r ?? validateGlsl(shaders[i].source, shaders[i].stage ?? 'frag'));
}

function runValidator(files: readonly string[]): Promise<string> {
  return new Promise((resolve, reject) => {
    execFile(
      'glslangValidator',
      [...files],
      { encoding: 'utf8', maxBuffer: 256 * 1024 * 1024 },
      (error, stdout, stderr) => {
        const spawnFailed = error && typeof (error as NodeJS.ErrnoException).code === 'string';
        if (spawnFailed)
          reject(
            new Error(
              `cannot run glslangValidator (${error.message}); install it with: sudo apt-get install glslang-tools`,
            ),
          );
        else resolve(`${stdout ?? ''}${stderr ?? ''}`);
      },
    );
  });
}

/** Each file's part of a multi-file log (null when the file's name line is missing). */
function splitSections(log: string, files: readonly string[]): (string | null)[] {
  const index = new Map(files.map((f, k) => [f, k]));
  const sections: (string[] | null)[] = files.map(() => null);
  let current: string[] | null = null;
  for (const line of log.split('\n')) {
    const k = index.get(line.trim());
    if (k !== undefined) {
      current = sections[k] = [];
      continue;
    }
    current?.push(line);
  }
  return sections.map((s) => (s === null ? null : s.join('\n')));
}
