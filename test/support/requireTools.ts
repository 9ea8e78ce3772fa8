/**
 * The native tools the suites need, or a thrown Error that says why they are missing and
 * how to install them. `npm test` installs both (scripts/ensure.mjs runs
 * scripts/setup-system.sh and npm ci, which builds the addon), so a suite that cannot get
 * them fails instead of skipping: a skipped check passes silently.
 */
import { spawnSync } from 'node:child_process';
import type { EglDevice } from '../../src/node/EglDevice';
import { sharedDevice } from '../../src/node/sharedDevice';

const message = (e: unknown): string => (e instanceof Error ? e.message : String(e));

/** The process's shared Mesa EGL device; throws when the addon or Mesa cannot be opened. */
export function requireMesa(): EglDevice {
  try {
    return sharedDevice();
  } catch (e) {
    throw new Error(
      `the Mesa EGL addon did not load: ${message(e)}; run npm ci (it builds the addon) and scripts/setup-system.sh (it installs Mesa EGL/GLES)`,
    );
  }
}

let glslangChecked = false;

/** Throws unless glslangValidator runs from the PATH. */
export function requireGlslang(): void {
  if (glslangChecked) return;
  const run = spawnSync('glslangValidator', ['--version'], { encoding: 'utf8' });
  if (run.error || run.status !== 0) {
    const why = run.error ? run.error.message : `exit status ${run.status}: ${run.stderr.trim()}`;
    throw new Error(`glslangValidator did not run (${why}); run scripts/setup-system.sh (it installs glslang-tools)`);
  }
  glslangChecked = true;
}
