// Child process of bench/meshes.ts: reads one mesh file with readMesh (as the editor and
// `texgraph render --mesh` do), optionally renders it 512x512 on Mesa, and prints the
// times and the peak RSS as JSON. A separate process so the peak belongs to that file alone.
import { readFileSync } from 'node:fs';
import { basename } from 'node:path';
import { readMesh } from '../src/mesh';
import { render } from '../src/node/render';
import { closeSharedDevice } from '../src/node/sharedDevice';
import { fbmGraph } from './fbmGraph';

const [path, renderIt] = [process.argv[2], process.argv[3] === 'render'];
const bytes = new Uint8Array(readFileSync(path));
const baseMiB = process.memoryUsage().rss / 2 ** 20;
const start = performance.now();
const { mesh } = await readMesh([{ name: basename(path), bytes }]);
const readMs = performance.now() - start;
const readPeakMiB = process.resourceUsage().maxRSS / 1024;
let renderMs: number | null = null;
if (renderIt) {
  const t = performance.now();
  await render(fbmGraph, { width: 512, height: 512, mesh });
  renderMs = performance.now() - t;
  closeSharedDevice();
}
process.stdout.write(
  JSON.stringify({
    triangles: mesh.indices.length / 3,
    readMs,
    renderMs,
    baseMiB,
    readPeakMiB,
    peakMiB: process.resourceUsage().maxRSS / 1024,
  }) + '\n',
);
