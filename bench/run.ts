// Runs the benchmarks and prints their figures: `npm run bench` (all) or
// `npm run bench -- compile` (those whose name contains an argument); `--json` prints JSON.
import type { Bench, Figure } from './bench';

// One line per bench module: add yours here.
const BENCHES: readonly (() => Promise<{ default: Bench }>)[] = [
  () => import('./compile'),
  () => import('./groups'),
  () => import('./render'),
  () => import('./pngExport'),
  () => import('./materialExport'),
  () => import('./bake'),
  () => import('./fractalFilter'),
  () => import('./codeNodes'),
  () => import('./meshes'),
];

const args = process.argv.slice(2);
const json = args.includes('--json');
const filters = args.filter((a) => a !== '--json');

const results: { bench: string; figures: readonly Figure[] }[] = [];
for (const load of BENCHES) {
  const bench = (await load()).default;
  if (filters.length && !filters.some((f) => bench.name.includes(f))) continue;
  if (!json) process.stdout.write(`${bench.name}\n`);
  const figures = await bench.run();
  results.push({ bench: bench.name, figures });
  if (json) continue;
  const width = Math.max(...figures.map((f) => f.label.length));
  for (const f of figures) {
    const value = Number.isInteger(f.value) ? String(f.value) : f.value.toFixed(f.value < 10 ? 3 : 1);
    process.stdout.write(
      `  ${f.label.padEnd(width)}  ${value.padStart(10)} ${f.unit}${f.note ? `  (${f.note})` : ''}\n`,
    );
  }
}
if (json) process.stdout.write(`${JSON.stringify(results, null, 2)}\n`);
