// Code nodes at the size people paste: the Green Marble example's code node with its body
// grown by repeating one line to 1,000, 4,000 and 10,000 lines (and to the 2 MiB limit).
// Figures: reading the text (texgraph's reader, and the parsers it was chosen against),
// compiling every shader `texgraph validate` checks, and the validate command itself as a
// child process (wall and CPU time, peak RSS from /usr/bin/time), with growth as ratios.
// Targets: 10,000 lines validate under 3 s and 300 MB; 1,000 -> 10,000 lines at most 12x.
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readdirSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { validationChecks } from '../src/cli/commands/validate';
import { analyseCode, MAX_CODE_LENGTH } from '../src/compiler/codeNode';
import { compile } from '../src/compiler/compile';
import { readCode } from '../src/compiler/readCode';
import type { GraphDocument } from '../src/graph/types';
import { median, type Bench, type Figure } from './bench';

const SIZES = [1000, 4000, 10000];
const LINE = '    s = s * 0.999 + 0.0005;';
const ROOT = new URL('..', import.meta.url).pathname;
// Not a dependency: measured when installed (npm install --no-save lezer-glsl).
const LEZER: string = 'lezer-glsl';

/** The example with its code node grown to `lines` lines (the repeated line after the body's first statement). */
export function grownExample(lines: number): GraphDocument {
  const doc = JSON.parse(readFileSync(join(ROOT, 'public/examples/code-green-marble.json'), 'utf8')) as GraphDocument;
  const node = doc.nodes.find((n) => n.type === 'code');
  if (!node?.code) throw new Error('the Green Marble example has no code node');
  const text = node.code.split('\n');
  const at = text.findIndex((l) => l.includes('float s ='));
  const grown = [
    ...text.slice(0, at + 1),
    ...Array<string>(Math.max(0, lines - text.length)).fill(LINE),
    ...text.slice(at + 1),
  ];
  return { ...doc, nodes: doc.nodes.map((n) => (n === node ? { ...n, code: grown.join('\n') } : n)) };
}

const codeOf = (doc: GraphDocument) => doc.nodes.find((n) => n.type === 'code')?.code ?? '';

/** Median ms of `fn` over texts made unique per run (a trailing comment), so no cache answers. */
function timed(text: string, runs: number, fn: (text: string) => unknown): number {
  const times: number[] = [];
  for (let i = 0; i < runs; i++) {
    const unique = `${text}\n// run ${i} ${Math.random()}`;
    const start = performance.now();
    fn(unique);
    times.push(performance.now() - start);
  }
  return median(times);
}

/** Compiles every shader validate checks, with the code node's text made unique first. */
function compileAll(doc: GraphDocument): void {
  const text = `${codeOf(doc)}\n// ${Math.random()}`;
  const fresh = { ...doc, nodes: doc.nodes.map((n) => (n.type === 'code' ? { ...n, code: text } : n)) };
  for (const check of validationChecks(fresh)) {
    const r = compile(fresh, check.options);
    if (!r.source && check.label === 'the graph output')
      throw new Error(`the grown example did not compile: ${r.diagnostics.map((d) => d.message).join('; ')}`);
  }
}

function newestMtime(dir: string): number {
  let newest = 0;
  for (const entry of readdirSync(dir, { withFileTypes: true })) {
    const path = join(dir, entry.name);
    newest = Math.max(newest, entry.isDirectory() ? newestMtime(path) : statSync(path).mtimeMs);
  }
  return newest;
}

/** The built command (what users run), rebuilt first when src/ or shaders/ changed since. */
function builtCli(): string {
  const cli = join(ROOT, 'dist/node/texgraph.js');
  if (
    !existsSync(cli) ||
    statSync(cli).mtimeMs < Math.max(newestMtime(join(ROOT, 'src')), newestMtime(join(ROOT, 'shaders')))
  ) {
    const build = spawnSync('npm', ['run', 'build:node'], { cwd: ROOT, stdio: 'ignore' });
    if (build.status !== 0) throw new Error('npm run build:node failed');
  }
  return join(ROOT, 'bin/texgraph.js');
}

/** One `texgraph validate FILE` run: wall ms, CPU ms (user + system, its children included) and peak RSS in MB. */
function validateRun(file: string, dir: string): { wall: number; cpu: number | null; rss: number | null } {
  const bin = builtCli();
  const useTime = existsSync('/usr/bin/time');
  const out = join(dir, 'time.txt');
  const args = useTime
    ? ['-f', '%M %U %S', '-o', out, process.execPath, bin, 'validate', file]
    : [bin, 'validate', file];
  const start = performance.now();
  const run = spawnSync(useTime ? '/usr/bin/time' : process.execPath, args, { encoding: 'utf8' });
  const wall = performance.now() - start;
  if (run.status !== 0) throw new Error(`texgraph validate failed: ${run.stderr}`);
  if (!useTime) return { wall, cpu: null, rss: null };
  const [kb, user, sys] = readFileSync(out, 'utf8').trim().split(/\s+/).map(Number);
  return { wall, cpu: (user + sys) * 1000, rss: kb / 1024 };
}

/** Times of another parser on the same text, when it is installed (it is not a dependency). */
async function otherParser(
  name: string,
  load: () => Promise<(text: string) => unknown>,
  text: string,
  runs: number,
): Promise<number | null> {
  try {
    const parse = await load();
    parse('float f(float x) { return x * 2.0; }');
    return timed(text, runs, parse);
  } catch {
    process.stderr.write(`  (${name} is not installed: npm install --no-save ${name} to compare it)\n`);
    return null;
  }
}

const bench: Bench = {
  name: 'code nodes',
  async run(): Promise<Figure[]> {
    const figures: Figure[] = [];
    const dir = mkdtempSync(join(tmpdir(), 'texgraph-code-bench-'));
    try {
      const docs = new Map(SIZES.map((n) => [n, grownExample(n)]));
      // Warm the JIT and the library (its functions are parsed once per process).
      for (let i = 0; i < 3; i++) compileAll(docs.get(1000) as GraphDocument);
      const read = new Map<number, number>();
      const compiled = new Map<number, number>();
      const validated = new Map<number, number>();
      for (const [lines, doc] of docs) {
        const text = codeOf(doc);
        read.set(lines, timed(text, 7, readCode));
        figures.push({
          label: `read ${lines} lines`,
          value: read.get(lines) as number,
          unit: 'ms',
          note: `texgraph's reader (readCode), ${(text.length / 1024).toFixed(0)} KiB, median of 7`,
        });
        figures.push({
          label: `check ${lines} lines`,
          value: timed(text, 5, analyseCode),
          unit: 'ms',
          note: 'analyseCode: read + names + loops + signature, median of 5',
        });
        const lezer = await otherParser(
          'lezer-glsl',
          async () => {
            const { parser } = (await import(LEZER)) as { parser: { parse(t: string): unknown } };
            return (t: string) => parser.parse(t);
          },
          text,
          3,
        );
        if (lezer !== null)
          figures.push({
            label: `lezer-glsl ${lines} lines`,
            value: lezer,
            unit: 'ms',
            note: 'its parse only (a concrete tree without the rules texgraph checks), median of 3',
          });
        const times: number[] = [];
        for (let i = 0; i < 5; i++) {
          const start = performance.now();
          compileAll(doc);
          times.push(performance.now() - start);
        }
        compiled.set(lines, median(times));
        figures.push({
          label: `compile ${lines} lines`,
          value: compiled.get(lines) as number,
          unit: 'ms',
          note: `every shader validate checks (${validationChecks(doc).length}), the text read once, median of 5`,
        });
        const file = join(dir, `code-${lines}.json`);
        writeFileSync(file, JSON.stringify(doc));
        const v = validateRun(file, dir);
        validated.set(lines, v.wall);
        figures.push({
          label: `validate ${lines} lines`,
          value: v.wall,
          unit: 'ms',
          note: `texgraph validate as a child process, wall${v.cpu !== null ? `; CPU ${v.cpu.toFixed(0)} ms` : ''}; target < 3000 at 10000 lines`,
        });
        if (v.rss !== null)
          figures.push({
            label: `validate ${lines} lines peak RSS`,
            value: v.rss,
            unit: 'MB',
            note: 'target < 300 at 10000 lines',
          });
      }
      // The same text a second time: the compile reads nothing (the cache keyed by the text).
      const cached = docs.get(10000) as GraphDocument;
      compile(cached);
      const again: number[] = [];
      for (let i = 0; i < 5; i++) {
        const start = performance.now();
        compile(cached);
        again.push(performance.now() - start);
      }
      figures.push({
        label: 'compile 10000 lines again',
        value: median(again),
        unit: 'ms',
        note: 'graph output, text seen before (cache hit), median of 5',
      });
      const shaderfrog = await otherParser(
        '@shaderfrog/glsl-parser',
        async () => {
          const { parser } = (await import('@shaderfrog/glsl-parser/index.js')) as {
            parser: { parse(t: string, o: object): unknown };
          };
          return (t: string) => parser.parse(t, { quiet: true, includeLocation: true });
        },
        codeOf(docs.get(1000) as GraphDocument),
        1,
      );
      if (shaderfrog !== null)
        figures.push({
          label: '@shaderfrog/glsl-parser 1000 lines',
          value: shaderfrog,
          unit: 'ms',
          note: 'the parser code nodes used before (quiet, with locations), one run: 4000 lines take tens of seconds',
        });
      const ratio = (m: Map<number, number>) => (m.get(10000) as number) / (m.get(1000) as number);
      figures.push({ label: 'read 10000 / 1000 lines', value: ratio(read), unit: 'x', note: 'linear would be 10' });
      figures.push({ label: 'compile 10000 / 1000 lines', value: ratio(compiled), unit: 'x', note: 'target <= 12' });
      figures.push({
        label: 'validate 10000 / 1000 lines',
        value: ratio(validated),
        unit: 'x',
        note: "target <= 12 (the command's fixed cost included)",
      });
      // At the size limit: what a code node of MAX_CODE_LENGTH costs to check.
      const limitLines = Math.floor(MAX_CODE_LENGTH / (LINE.length + 1)) - 10;
      const atLimit = codeOf(grownExample(limitLines));
      figures.push({
        label: `check at the limit (${limitLines} lines)`,
        value: timed(atLimit, 3, analyseCode),
        unit: 'ms',
        note: `${(atLimit.length / 1024 / 1024).toFixed(2)} MiB of the ${MAX_CODE_LENGTH / 1024 / 1024} MiB a code node may hold`,
      });
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
    return figures;
  },
};
export default bench;
