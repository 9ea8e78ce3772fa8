// Reading users' meshes: readMesh time and the peak memory of the process for generated
// bumpy spheres of 100k and 1M triangles as GLB and OBJ (and 3M as GLB, MAX_MESH_TRIANGLES),
// and a 512x512 Mesa render of the GLBs. Each file is read in its own process
// (bench/meshRead.ts) so each peak belongs to that file alone; "base" is that process's RSS
// before reading (Node, tsx and the file's bytes).
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Bench, Figure } from './bench';
import { modelGlb, modelObj } from './meshModel';

const here = dirname(fileURLToPath(import.meta.url));

interface Reading {
  triangles: number;
  readMs: number;
  renderMs: number | null;
  baseMiB: number;
  readPeakMiB: number;
  peakMiB: number;
}

function readInChild(path: string, renderIt: boolean): Reading {
  const run = spawnSync(
    process.execPath,
    ['--no-deprecation', '--import', 'tsx', join(here, 'meshRead.ts'), path, ...(renderIt ? ['render'] : [])],
    { encoding: 'utf8', maxBuffer: 1 << 20 },
  );
  if (run.status !== 0) throw new Error(`reading ${path} failed: ${run.stderr}`);
  return JSON.parse(run.stdout.trim().split('\n').pop() as string) as Reading;
}

const CASES: readonly { triangles: number; format: 'glb' | 'obj'; render: boolean }[] = [
  { triangles: 100_000, format: 'glb', render: true },
  { triangles: 100_000, format: 'obj', render: false },
  { triangles: 1_000_000, format: 'glb', render: true },
  { triangles: 1_000_000, format: 'obj', render: false },
  { triangles: 3_000_000, format: 'glb', render: false },
];

const bench: Bench = {
  name: 'meshes',
  async run() {
    const dir = mkdtempSync(join(tmpdir(), 'texgraph-bench-mesh-'));
    const figures: Figure[] = [];
    try {
      for (const c of CASES) {
        const path = join(dir, `model-${c.triangles}.${c.format}`);
        writeFileSync(path, c.format === 'glb' ? await modelGlb(c.triangles) : modelObj(c.triangles));
        const mib = statSync(path).size / 2 ** 20;
        const r = readInChild(path, c.render);
        const name = `${c.format.toUpperCase()} ${(r.triangles / 1000).toFixed(0)}k triangles`;
        const note = `${mib.toFixed(0)} MiB file`;
        figures.push({ label: `read ${name}`, value: r.readMs, unit: 'ms', note });
        figures.push({
          label: `peak RSS reading ${name}`,
          value: r.readPeakMiB,
          unit: 'MiB',
          note: `${(r.readPeakMiB - r.baseMiB).toFixed(0)} MiB over the ${r.baseMiB.toFixed(0)} MiB before reading`,
        });
        if (r.renderMs !== null) {
          figures.push({ label: `render ${name} 512x512 (Mesa)`, value: r.renderMs, unit: 'ms', note: 'fBm graph' });
          figures.push({ label: `peak RSS after rendering ${name}`, value: r.peakMiB, unit: 'MiB' });
        }
        rmSync(path);
      }
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
    return figures;
  },
};

export default bench;
