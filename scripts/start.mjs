#!/usr/bin/env node
/**
 * `npm start`: serves the production build of the editor (one bundle, minified, so the
 * first preview is on screen in well under the time the dev server's hundreds of module
 * requests take), building it only when its inputs changed since the last build: a
 * second start is instant. `npm run dev` is the Vite dev server (hot reload) for
 * working on texgraph itself.
 *
 *   node scripts/start.mjs [--no-open] [--port N]
 */
import { createHash } from 'node:crypto';
import { existsSync, readdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { join, relative } from 'node:path';
import { spawnSync, spawn } from 'node:child_process';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('..', import.meta.url));
const outDir = join(root, 'dist', 'web');
const stampFile = join(outDir, '.build-inputs');
// what the web build reads: sources, shaders, static files, and the build's own configuration
const INPUTS = [
  'src',
  'shaders',
  'public',
  'index.html',
  'vite.config.ts',
  'package.json',
  'package-lock.json',
  'tsconfig.json',
];
const SKIP = new Set(['node_modules', '.git', 'dist']);

/** Paths of every file under the inputs, sorted, so the hash does not depend on directory order. */
function files(path) {
  if (!existsSync(path)) return [];
  const s = statSync(path);
  if (s.isFile()) return [path];
  return readdirSync(path)
    .filter((name) => !SKIP.has(name))
    .sort()
    .flatMap((name) => files(join(path, name)));
}

/** A hash of the inputs' names and contents: a touched but unchanged file does not rebuild. */
function inputsHash() {
  const h = createHash('sha256');
  for (const f of INPUTS.flatMap((p) => files(join(root, p)))) {
    h.update(relative(root, f));
    h.update('\0');
    h.update(readFileSync(f));
    h.update('\0');
  }
  return h.digest('hex');
}

function run(command, args) {
  const r = spawnSync(command, args, { cwd: root, stdio: 'inherit' });
  if (r.status !== 0) {
    console.error(
      `texgraph: \`${command} ${args.join(' ')}\` failed (exit ${r.status ?? r.signal}); fix the error above, or run \`npm run dev\` for the dev server.`,
    );
    process.exit(r.status ?? 1);
  }
}

const argv = process.argv.slice(2);
const hash = inputsHash();
const built =
  existsSync(stampFile) && existsSync(join(outDir, 'index.html')) ? readFileSync(stampFile, 'utf8').trim() : '';
if (built === hash) console.log('texgraph: the build in dist/web is up to date');
else {
  console.log(
    built
      ? 'texgraph: sources changed since the last build; building dist/web'
      : 'texgraph: building dist/web (once; later starts reuse it until the sources change)',
  );
  run(process.execPath, [join(root, 'node_modules', 'vite', 'bin', 'vite.js'), 'build', '--logLevel', 'warn']);
  writeFileSync(stampFile, `${hash}\n`);
}
const vite = spawn(
  process.execPath,
  [
    join(root, 'node_modules', 'vite', 'bin', 'vite.js'),
    'preview',
    ...(argv.includes('--no-open') ? [] : ['--open']),
    ...argv.filter((a) => a !== '--no-open'),
  ],
  { cwd: root, stdio: 'inherit' },
);
for (const signal of ['SIGINT', 'SIGTERM']) process.on(signal, () => vite.kill(signal));
vite.on('exit', (code) => process.exit(code ?? 0));
