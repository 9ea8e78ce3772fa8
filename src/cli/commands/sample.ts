/** texgraph sample: a graph's values at positions read from stdin, as 32-bit floats. */
import { readFile } from 'node:fs/promises';
import { sampleGraph } from '../../node/sample';
import { num, parse, str } from '../args';
import type { Command } from '../command';
import { CliError, EXIT, usageError } from '../exitCodes';
import { formatDiagnostic } from '../formatDiagnostic';
import { readAll, write } from '../io';
import { loadGraph } from '../loadGraph';
import { openDevice } from '../openDevice';
import { parseTarget } from '../parseTarget';
import { readErrorReason } from '../readErrorReason';
import { reportError } from '../reportError';

const help = `Usage: texgraph sample GRAPH [--target NODE[:PORT]] [--time T] [--points FILE] < points.json

Reads a JSON array of [x, y, z] positions (from stdin, or --points FILE) and prints a
JSON array with the output's value at each position, evaluated on the GPU at exactly
that tg_position (normal +z, uv = x, y) and read back as 32-bit floats: a number for a
float output, an array for a vector output.

Options:
  --target NODE[:PORT]   a node's output instead of the graph output; GROUP/NODE[:PORT]
                         reaches into group instances
  --time T               seconds, the value of Time nodes (default 0)
  --points FILE          read the positions from FILE instead of stdin
  -h, --help             this help

Example: echo '[[0.1, 0.2, 0.3], [1, 2, 3]]' | texgraph sample marble.json --target noise1

Exit codes: 0 ok, 1 graph errors or malformed points (on stderr), 2 usage, 3 environment.`;

/** Parses the points text; errors name the JSON path of the bad entry. */
export function parsePoints(text: string, source: string): number[][] {
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch (e) {
    throw new CliError(
      `${source}: not JSON: ${(e as Error).message}; expected an array of [x, y, z] positions`,
      EXIT.input,
      true,
    );
  }
  if (!Array.isArray(value))
    throw new CliError(
      `${source}: expected a JSON array of [x, y, z] positions, got ${value === null ? 'null' : typeof value}`,
      EXIT.input,
      true,
    );
  value.forEach((p: unknown, i) => {
    if (!Array.isArray(p) || p.length !== 3 || !p.every((c) => typeof c === 'number' && Number.isFinite(c))) {
      throw new CliError(
        `${source}: [${i}]: expected [x, y, z] with three finite numbers, got ${JSON.stringify(p)}`,
        EXIT.input,
        true,
      );
    }
  });
  return value as number[][];
}

/** `texgraph sample`. */
export const sampleCommand: Command = {
  name: 'sample',
  summary: "print a graph's values at [x, y, z] positions read from stdin (32-bit floats)",
  help,
  async run(argv, io) {
    const args = parse('sample', argv, {
      target: { type: 'string' },
      time: { type: 'string' },
      points: { type: 'string' },
    });
    if (args.values.help) return write(io.stdout, help + '\n').then(() => EXIT.ok);
    if (args.positionals.length !== 1)
      throw usageError(`sample takes one GRAPH file, got ${args.positionals.length}`, 'sample');
    const target = parseTarget(str(args, 'target'), 'sample');
    const time = num(args, 'time', 0, 'sample');
    const pointsFile = str(args, 'points');
    const { file, doc, warnings } = await loadGraph(args.positionals[0]);
    for (const w of warnings) await write(io.stderr, formatDiagnostic(file, w) + '\n');
    if (!pointsFile && (io.stdin as { isTTY?: boolean }).isTTY)
      throw usageError(
        'sample reads the points from stdin: pipe them in (texgraph sample g.json < points.json) or pass --points FILE',
        'sample',
      );
    let text: string;
    try {
      text = pointsFile ? await readFile(pointsFile, 'utf8') : await readAll(io.stdin);
    } catch (e) {
      throw new CliError(
        `${pointsFile ?? 'stdin'}: cannot read the points: ${readErrorReason(e, 'points file')}`,
        EXIT.input,
        true,
      );
    }
    const points = parsePoints(text, pointsFile ?? 'stdin');
    openDevice();
    let values;
    try {
      values = await sampleGraph(doc, points, { target, time });
    } catch (e) {
      const { lines, code } = reportError(e, file);
      throw new CliError(lines.join('\n'), code, true);
    }
    await write(io.stdout, JSON.stringify(values) + '\n');
    return EXIT.ok;
  },
};
