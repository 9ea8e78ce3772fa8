// Installs what is missing before start/test/bench: Debian packages (through
// setup-system.sh), npm dependencies (when node_modules is absent or older than the
// lockfile) and examples/three's own. Plain Node with no dependencies, so it runs on a fresh clone.
import { execFileSync } from 'node:child_process';
import { existsSync, statSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { join } from 'node:path';

const root = fileURLToPath(new URL('..', import.meta.url));
const run = (cmd, args) => execFileSync(cmd, args, { cwd: root, stdio: 'inherit' });

try {
  run('bash', [join(root, 'scripts', 'setup-system.sh')]);
} catch {
  process.exit(1);
}

const stamp = join(root, 'node_modules', '.texgraph-installed');
const lock = join(root, 'package-lock.json');
const stale = !existsSync(stamp) || (existsSync(lock) && statSync(lock).mtimeMs > statSync(stamp).mtimeMs);
if (stale) {
  console.error('texgraph: installing npm dependencies');
  run('npm', existsSync(lock) ? ['ci', '--no-audit', '--no-fund'] : ['install', '--no-audit', '--no-fund']);
  writeFileSync(stamp, new Date().toISOString() + '\n');
}

// examples/three has its own dependencies (three is not one of texgraph's), and its test
// runs in npm test: install them when missing or older than the example's lockfile.
const three = join(root, 'examples', 'three');
const threeStamp = join(three, 'node_modules', '.texgraph-installed');
const threeLock = join(three, 'package-lock.json');
const threeStale =
  !existsSync(join(three, 'node_modules', 'three', 'package.json')) ||
  !existsSync(threeStamp) ||
  [threeLock, join(three, 'package.json')].some(
    (f) => existsSync(f) && statSync(f).mtimeMs > statSync(threeStamp).mtimeMs,
  );
if (existsSync(join(three, 'package.json')) && threeStale) {
  console.error('texgraph: installing examples/three dependencies');
  run(
    'npm',
    existsSync(threeLock)
      ? ['ci', '--prefix', three, '--no-audit', '--no-fund']
      : ['install', '--prefix', three, '--no-audit', '--no-fund'],
  );
  writeFileSync(threeStamp, new Date().toISOString() + '\n');
}
