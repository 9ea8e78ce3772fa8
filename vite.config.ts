import { defineConfig } from 'vite';
import wasm from 'vite-plugin-wasm';

export default defineConfig({
  root: '.',
  publicDir: 'public',
  // mikktspace (the in-browser bake's tangents) is wasm-pack's bundler build: an ES module importing its .wasm
  plugins: [wasm()],
  build: { outDir: 'dist/web', sourcemap: true },
  server: { host: '127.0.0.1', port: 5173 },
  // `npm start` serves the build (scripts/start.mjs) where `npm run dev` serves the sources
  preview: { host: '127.0.0.1', port: 5173 },
  // The pages whose imports Vite pre-bundles at start: examples/three is a project of its own
  // (it imports the built package), and scanning it failed the whole scan, so dependencies
  // were found one request at a time instead.
  // mikktspace stays out of the pre-bundle, where its .wasm import would not resolve.
  optimizeDeps: { entries: ['index.html', 'e2e/**/*.html', 'test/**/*.html'], exclude: ['mikktspace'] },
});
