/** texgraph golden: render every case, compare with the goldens, write diff images for failures. */
import { stat } from 'node:fs/promises';
import { runGolden, type GoldenResult } from '../../node/golden';
import { graphCases, libraryCases, type GoldenCase } from '../../node/goldenCases';
import { parse, str } from '../args';
import type { Command } from '../command';
import { CliError, EXIT, usageError } from '../exitCodes';
import { write } from '../io';
import { openDevice } from '../openDevice';
import { readErrorReason } from '../readErrorReason';

const help = `Usage: texgraph golden DIR [--graphs GRAPH_DIR]... [--library] [--update] [--results DIR]

Renders every case and compares it pixel by pixel with its golden image
DIR/<case>.<renderer>.png (renderer e.g. mesa-llvmpipe). A pixel fails when a channel
differs by more than 2/255, a case when more than 0.1% of its pixels fail. For each
failure, <case>.actual.png, .expected.png and .diff.png (failing pixels red) are
written to the results folder. DIR/manifest.json records the renderer versions.
Goldens no case uses are reported as stale (and deleted by --update).

Cases: every *.json graph in each GRAPH_DIR (default: DIR itself), rendered at
128x128 on the plane and on a sphere; with --library also every library node, at
64x64 on the plane.

Options:
  --graphs GRAPH_DIR   a folder of graph files to use as cases (repeatable)
  --library            add a case per library node
  --update             rewrite the goldens that fail or are missing (review them before
                       committing; CI never passes this)
  --results DIR        where failure images go (default test-results/golden)
  -h, --help           this help

Exit codes: 0 all pass (or all updated), 1 any failure, 2 usage, 3 environment.`;

/** Why `path` is not a folder to read ("no such folder", "a file, not a folder"), or null when it is one. */
async function notAFolder(path: string): Promise<string | null> {
  try {
    return (await stat(path)).isDirectory() ? null : 'a file, not a folder';
  } catch (e) {
    return readErrorReason(e, 'folder').replace(/^no such file$/, 'no such folder');
  }
}

/** `texgraph golden`. */
export const goldenCommand: Command = {
  name: 'golden',
  summary: 'compare renders with golden images (and --update them)',
  help,
  async run(argv, io) {
    const args = parse('golden', argv, {
      graphs: { type: 'string', multiple: true },
      library: { type: 'boolean' },
      update: { type: 'boolean' },
      results: { type: 'string' },
    });
    if (args.values.help) return write(io.stdout, help + '\n').then(() => EXIT.ok);
    if (args.positionals.length !== 1)
      throw usageError(`golden takes one DIR, got ${args.positionals.length}`, 'golden');
    const dir = args.positionals[0];
    const dirProblem = await notAFolder(dir);
    if (dirProblem)
      throw new CliError(`${dir}: ${dirProblem} (DIR is the folder holding the golden images)`, EXIT.input);
    const graphDirs = (args.values.graphs as string[] | undefined) ?? [dir];
    const cases: GoldenCase[] = [];
    for (const g of graphDirs) {
      const problem = await notAFolder(g);
      if (problem) throw new CliError(`${g}: ${problem} (--graphs takes a folder of graph files)`, EXIT.input);
      cases.push(...(await graphCases(g, graphDirs.length > 1 || args.values.library ? 'example-' : '')));
    }
    if (args.values.library) cases.push(...libraryCases());
    const names = new Set<string>();
    for (const c of cases) {
      if (names.has(c.name))
        throw new CliError(`two cases are named "${c.name}" (${c.origin}); rename one graph file`, EXIT.input);
      names.add(c.name);
    }
    if (cases.length === 0)
      throw new CliError(
        `no cases: ${graphDirs.join(', ')} hold no *.json graphs (add --library for the node library)`,
        EXIT.input,
      );
    openDevice();
    const update = args.values.update === true;
    const results = await runGolden(cases, {
      dir,
      results: str(args, 'results'),
      update,
      onResult: (r: GoldenResult) => {
        if (r.status === 'pass') return;
        const stream =
          r.status === 'updated' || r.status === 'created' || (r.status === 'stale' && update) ? io.stdout : io.stderr;
        stream.write(`${r.status}: ${r.message}\n`);
      },
    });
    const count = (s: GoldenResult['status']) => results.filter((r) => r.status === s).length;
    const bad = count('fail') + count('missing') + count('error');
    const summary = [
      `${count('pass')} passed`,
      bad ? `${bad} failed` : '',
      count('updated') ? `${count('updated')} updated` : '',
      count('created') ? `${count('created')} created` : '',
    ]
      .filter(Boolean)
      .join(', ');
    await write(io.stdout, `golden: ${results.length} cases: ${summary}\n`);
    // An update fixes failures and missing goldens, but not cases that cannot render.
    return count('error') || (!update && bad) ? EXIT.input : EXIT.ok;
  },
};
