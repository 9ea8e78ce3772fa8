/** texgraph render: graphs to PNGs, tiled and streamed so sizes up to 16384x16384 fit in little memory. */
import { basename, join } from 'node:path';
import { openAtomicOutput } from '../../node/atomicOutput';
import { makeFolder } from '../../node/makeFolder';
import { DEFAULT_PNG_LEVEL } from '../../node/PngWriter';
import { MeshError } from '../../mesh/meshError';
import { readMeshFile } from '../../node/readMeshFile';
import { renderToPng, shapeProblem, SHAPES, type RenderOptions, type Shape } from '../../node/render';
import { isWriteError, writeErrorMessage } from '../../node/writeErrors';
import { choice, num, parse, pngLevel, size, str } from '../args';
import type { Command } from '../command';
import { CliError, EXIT, usageError } from '../exitCodes';
import { formatDiagnostic } from '../formatDiagnostic';
import { write, type CliIo } from '../io';
import { graphName, loadGraph } from '../loadGraph';
import { openDevice } from '../openDevice';
import { parseTarget } from '../parseTarget';
import { progressBar } from '../progressBar';
import { reportError } from '../reportError';
import { parseShard, shardOf, type Shard } from '../shard';

const MAX = 16384;

const help = `Usage: texgraph render GRAPH -o OUT.png [--size WxH] [--shape SHAPE | --mesh FILE] [--time T] [--target NODE[:PORT]] [--tileable]
       texgraph render GRAPH... -o DIR [--shard K/N] [options]

Renders GRAPH headless (Mesa EGL) into an 8-bit RGBA PNG. Large images render in tiles
and are compressed row by row as they come, so a 16384x16384 image needs no more than a
few hundred MiB of memory. A progress bar is shown on a terminal.

Several graphs (a batch export) render into the folder DIR, created when missing, each as
DIR/NAME.png where NAME is its file name without .json (and .texgraph); each written
file is listed on stdout. A graph that fails is reported and the others still render.
With --shard K/N only the K-th of N equal parts of the graphs (sorted by path) renders,
so the machines of a CI matrix (one per K) share a batch between them.

Options:
  -o, --output FILE|DIR  the PNG to write, or the folder for several graphs (or for one,
                         when it ends in /); a PNG is written only when its render
                         succeeds
  --size WxH             image size, up to ${MAX}x${MAX} (default 1024x1024; N means NxN)
  --shape SHAPE          slice (default: the 2D slice, texture x/y = image x/y over [0, 1]),
                         sphere, cube or cylinder (solids under a three-quarter camera
                         that frames the whole shape, displaced by the graph's
                         displacement and lit by a headlight, as in the editor)
  --mesh FILE            your own mesh instead of a shape: a .glb, a .gltf (its buffers
                         next to it) or an .obj, framed and lit as the solids, the
                         texture at its position normalised to its bounding box and
                         moved by the graph's mesh transform; displaced by the graph
                         only when dense enough (see the README, "Your own mesh")
  --time T               seconds, the value of Time nodes (default 0)
  --target NODE[:PORT]   render one node's output instead of the graph output
  --tileable             make the image repeat seamlessly (slice only): the slice is
                         cross-faded with its copies shifted by one period over the last
                         half of each axis. Graphs built on the tileable (periodic) noise
                         bases tile exactly without it when the slice spans whole periods.
  --background RRGGBB[AA] behind solids (default transparent)
  --level N              PNG compression level 0-9 (default ${DEFAULT_PNG_LEVEL}: fast, rows filtered
                         with Up; from 6 on rows are filtered with Paeth for smaller
                         files, 9 is the smallest and slowest)
  --shard K/N            render only part K (from 1) of N of the graphs, sorted by path;
                         -o is then always the folder
  -q, --quiet            no progress bar
  -h, --help             this help

Exit codes: 0 ok, 1 graph or GLSL errors (listed on stderr; in a batch, any graph's),
2 usage, 3 environment (no Mesa EGL renderer, cannot write the output).`;

function background(text: string | undefined): [number, number, number, number] | undefined {
  if (text === undefined) return undefined;
  const m = /^#?([0-9a-f]{6})([0-9a-f]{2})?$/i.exec(text);
  if (!m) throw usageError(`--background must be RRGGBB or RRGGBBAA in hex (e.g. 202020), got "${text}"`, 'render');
  const hex = m[1] + (m[2] ?? 'ff');
  return [0, 2, 4, 6].map((i) => parseInt(hex.slice(i, i + 2), 16) / 255) as [number, number, number, number];
}

/** What every graph of one command line renders with. */
type RenderSettings = RenderOptions & { readonly level: number };

/**
 * Which graph goes to which PNG. One graph goes to `output` unless it ends in a slash
 * or a shard is asked for; several (or one, then) go into the folder `output`, named
 * after their files. Names are checked across all the graphs, so every shard of a
 * batch refuses the same clash.
 */
function outputsFor(
  graphs: readonly string[],
  output: string,
  shard: Shard | undefined,
): { batch: boolean; list: [string, string][] } {
  // one graph: -o is the file (a folder there is refused, as by compile) unless it ends in a slash
  if (graphs.length === 1 && !shard && !/[\\/]$/.test(output)) return { batch: false, list: [[graphs[0], output]] };
  const byName = new Map<string, string>();
  const list = graphs.map((graph): [string, string] => {
    const name = graphName(graph);
    const other = byName.get(name);
    if (other !== undefined)
      throw usageError(
        `${other} and ${graph} would both render to ${join(output, `${name}.png`)}: render them into different folders`,
        'render',
      );
    byName.set(name, graph);
    return [graph, join(output, `${name}.png`)];
  });
  const mine = shard ? shardOf(list, shard, ([graph]) => graph) : list;
  // an existing folder is fine, a file of that name is not
  try {
    makeFolder(output);
  } catch (e) {
    throw new CliError((e as Error).message, EXIT.environment);
  }
  return { batch: true, list: mine };
}

/** Renders one graph file into `output`, whole or not at all. */
async function renderOne(
  graph: string,
  output: string,
  options: RenderSettings,
  io: CliIo,
  quiet: boolean,
): Promise<void> {
  const { file, doc, warnings } = await loadGraph(graph);
  for (const w of warnings) await write(io.stderr, formatDiagnostic(file, w) + '\n');
  openDevice();
  const { width, height } = options;
  const bar =
    io.stderr.isTTY && !quiet && width * height >= 1 << 20
      ? progressBar(io.stderr, `rendering ${basename(file)} ${width}x${height}`)
      : null;
  // Whole or nothing: a failed render or a full disk leaves no file under the output's name.
  let out;
  try {
    out = await openAtomicOutput(output);
  } catch (e) {
    throw new CliError((e as Error).message, EXIT.environment);
  }
  try {
    await renderToPng(doc, out.stream, { ...options, onProgress: bar?.update });
  } catch (e) {
    bar?.finish();
    await out.abort();
    // A write failure is the environment's; anything else is the graph's (or a bug).
    if (isWriteError(e)) throw new CliError(writeErrorMessage(output, e, out.direct), EXIT.environment);
    const { lines, code } = reportError(e, file);
    throw new CliError(lines.join('\n'), code, true);
  }
  bar?.finish();
  try {
    await out.commit();
  } catch (e) {
    throw new CliError((e as Error).message, EXIT.environment);
  }
}

/** Reads --mesh once for every graph; its problems are the input's (exit 1), its warnings go to stderr. */
async function loadMesh(path: string, io: CliIo): Promise<RenderOptions['mesh']> {
  try {
    const { mesh, warnings } = await readMeshFile(path);
    for (const w of warnings) await write(io.stderr, `${w}\n`);
    return mesh;
  } catch (e) {
    if (e instanceof MeshError) throw new CliError(e.message, EXIT.input, true);
    throw e;
  }
}

/** `texgraph render`. */
export const renderCommand: Command = {
  name: 'render',
  summary: 'render a graph to a PNG (tiled, up to 16384x16384)',
  help,
  async run(argv, io) {
    const args = parse('render', argv, {
      output: { type: 'string', short: 'o' },
      size: { type: 'string' },
      shape: { type: 'string' },
      mesh: { type: 'string' },
      time: { type: 'string' },
      target: { type: 'string' },
      tileable: { type: 'boolean' },
      background: { type: 'string' },
      level: { type: 'string' },
      shard: { type: 'string' },
      quiet: { type: 'boolean', short: 'q' },
    });
    if (args.values.help) return write(io.stdout, help + '\n').then(() => EXIT.ok);
    if (args.positionals.length === 0) throw usageError('render needs a GRAPH file', 'render');
    const output = str(args, 'output');
    if (!output) throw usageError('render needs -o OUT.png (or -o DIR for several graphs)', 'render');
    const [width, height] = size(str(args, 'size') ?? '1024x1024', MAX, 'render');
    if (str(args, 'shape') === 'plane') throw usageError(`--shape: ${shapeProblem('plane')}`, 'render');
    const shape = choice<Shape>(args, 'shape', SHAPES, 'slice', 'render');
    const meshPath = str(args, 'mesh');
    if (meshPath !== undefined && str(args, 'shape') !== undefined)
      throw usageError(`--mesh is drawn instead of a shape: give --mesh or --shape, not both`, 'render');
    const tileable = args.values.tileable === true;
    if (meshPath !== undefined && tileable)
      throw usageError('--tileable needs --shape slice: a mesh cannot repeat', 'render');
    if (tileable && shape !== 'slice')
      throw usageError(`--tileable needs --shape slice (got ${shape}): only the 2D slice can repeat`, 'render');
    const level = pngLevel(args, DEFAULT_PNG_LEVEL, 'render');
    const mesh = meshPath === undefined ? undefined : await loadMesh(meshPath, io);
    const options: RenderSettings = {
      width,
      height,
      ...(mesh ? { mesh } : { shape }),
      tileable,
      level,
      time: num(args, 'time', 0, 'render'),
      target: parseTarget(str(args, 'target'), 'render'),
      background: background(str(args, 'background')),
    };
    const quiet = args.values.quiet === true;
    const shardText = str(args, 'shard');
    const shard = shardText === undefined ? undefined : parseShard(shardText, 'render');
    const jobs = outputsFor(args.positionals, output, shard);
    if (shard && jobs.list.length === 0) {
      await write(
        io.stderr,
        `texgraph: shard ${shard.index}/${shard.total} has no graphs to render (${args.positionals.length} graphs in ${shard.total} parts)\n`,
      );
      return EXIT.ok;
    }
    if (!jobs.batch) {
      await renderOne(jobs.list[0][0], jobs.list[0][1], options, io, quiet);
      return EXIT.ok;
    }
    // A batch goes on past a graph that fails; the environment failing (no renderer, a full disk) stops it.
    let failed = false;
    for (const [graph, png] of jobs.list) {
      try {
        await renderOne(graph, png, options, io, quiet);
        await write(io.stdout, `${png}\n`);
      } catch (e) {
        if (!(e instanceof CliError) || e.exitCode !== EXIT.input) throw e;
        await write(io.stderr, reportError(e).lines.join('\n') + '\n');
        failed = true;
      }
    }
    return failed ? EXIT.input : EXIT.ok;
  },
};
