#!/usr/bin/env node
// The texgraph command. Runs the build in dist/node/ (made by `npm install` through the
// "prepare" script, or by `npm run build:node`); see `texgraph --help`.
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

const built = new URL('../dist/node/texgraph.js', import.meta.url);
if (!existsSync(fileURLToPath(built))) {
  const root = fileURLToPath(new URL('..', import.meta.url));
  process.stderr.write(
    `texgraph: not built yet (dist/node/texgraph.js is missing); run \`npm install\` or \`npm run build:node\` in ${root}\n`,
  );
  process.exit(3);
}
await import(built.href);
