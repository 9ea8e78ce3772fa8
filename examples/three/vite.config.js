// Vite for the example. Inside the texgraph repository, `texgraph` is the library's
// source (no build step needed), `texgraph/three` too; in your own project drop the alias: `npm install
// texgraph` and the import resolves to the package.
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

export default defineConfig({
  resolve: {
    alias: [
      { find: /^texgraph\/three$/, replacement: fileURLToPath(new URL('../../src/three.ts', import.meta.url)) },
      { find: /^texgraph$/, replacement: fileURLToPath(new URL('../../src/index.ts', import.meta.url)) },
    ],
    // One three: the helper's source imports it from the repository, the example from its own node_modules.
    dedupe: ['three'],
  },
  server: { fs: { allow: [fileURLToPath(new URL('../..', import.meta.url))] } },
});
