// Builds the public browser API (src/index.ts) and the three.js helper (src/three.ts) as ES
// module libraries into dist/lib/ (texgraph.js, three.js; shared code in chunks/).
// Runtime dependencies stay imports, so an app's bundler shares one copy of each with its
// own code; the generated shader sources are bundled in.
import { defineConfig } from 'vite';
import pkg from './package.json' with { type: 'json' };

const dependencies = [...Object.keys(pkg.dependencies ?? {}), ...Object.keys(pkg.peerDependencies ?? {})];

export default defineConfig({
  publicDir: false,
  build: {
    outDir: 'dist/lib',
    emptyOutDir: true,
    target: 'es2022',
    sourcemap: true,
    minify: false,
    lib: {
      entry: { texgraph: 'src/index.ts', three: 'src/three.ts' },
      formats: ['es'],
      fileName: (_format, name) => `${name}.js`,
    },
    rollupOptions: {
      external: (id) => dependencies.some((d) => id === d || id.startsWith(`${d}/`)),
      output: { chunkFileNames: 'chunks/[name]-[hash].js' },
    },
  },
});
