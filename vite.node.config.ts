// Builds the Node side (the texgraph command and the public Node API) into dist/node/,
// with every dependency bundled: the bin then needs only Node and the native addon.
import { defineConfig } from 'vite';

export default defineConfig({
  publicDir: false,
  build: {
    ssr: true,
    outDir: 'dist/node',
    emptyOutDir: true,
    target: 'node20',
    sourcemap: true,
    minify: false,
    // mikktspace's WebAssembly (the bake's tangents) is an asset the bundle loads beside it
    ssrEmitAssets: true,
    rollupOptions: {
      input: { texgraph: 'src/cli/texgraph.ts', node: 'src/node.ts' },
      output: { format: 'es', entryFileNames: '[name].js', chunkFileNames: 'lib/[name].js' },
    },
  },
  ssr: { noExternal: true, target: 'node' },
});
