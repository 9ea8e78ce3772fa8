/** texgraph bake: a graph's material baked into a mesh's UV atlas, as one GLB of the mesh or a preset's maps. */
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { PRESET_NAMES, setName, type PresetName } from '../../export/index';
import { MeshError } from '../../mesh/index';
import { bake, type BakeTarget } from '../../node/bake';
import { readMeshFile } from '../../node/readMeshFile';
import { choice, parse, pngLevel, squareSize, str } from '../args';
import type { Command } from '../command';
import { CliError, EXIT, usageError } from '../exitCodes';
import { formatDiagnostic } from '../formatDiagnostic';
import { write } from '../io';
import { graphName, loadGraph } from '../loadGraph';
import { openDevice } from '../openDevice';
import { printable } from '../printable';
import { reportError } from '../reportError';

const MAX = 8192;
const SOLIDS = ['sphere', 'cube', 'cylinder'] as const;

const help = `Usage: texgraph bake GRAPH (--mesh MODEL | --shape SHAPE) -o OUT [--size N] [--preset NAME]

Bakes GRAPH's material into the UV atlas of a mesh, headless: every texel gets the
material at the surface point its UVs map it to (texture space: the mesh's bounding box,
centred, its largest half-extent 1), normals in the mesh's tangent space (its tangents, or
MikkTSpace's), and the texels around every UV island padded from its edge. Without
--preset, OUT is one .glb: the mesh with the maps embedded; with one, OUT is a folder of
that preset's maps. Warnings about the UVs (outside [0, 1], overlapping) go to stderr.

Options:
  --mesh MODEL       a .glb, .gltf (its buffers beside it) or .obj with UVs
  --shape SHAPE      bake onto a built-in solid instead: ${SOLIDS.join(', ')} (the cube's
                     faces and the cylinder's side and caps laid out side by side)
  -o, --output OUT   the .glb to write, or the folder for --preset (created when missing)
  --size N           width and height of every map, up to ${MAX} (default 2048)
  --preset NAME      write the maps of one preset instead: ${PRESET_NAMES.join(', ')}
  --glb              with --preset, also write NAME.glb into the folder
  --padding N        texels of padding around every island, or "all" to fill up to the
                     next island (default 16 at 2048, scaled with the size)
  --name NAME        the name in file names and in the GLB (default: GRAPH's file name)
  --level N          PNG compression level 0-9 (default 6)
  -h, --help         this help

Exit codes: 0 ok, 1 graph, GLSL or mesh errors (a mesh without UVs, a broken file),
2 usage, 3 environment (no Mesa EGL renderer, cannot write the output).`;

/** `texgraph bake`. */
export const bakeCommand: Command = {
  name: 'bake',
  summary: "bake a graph's material into a mesh's UVs: one GLB, or any preset's maps",
  help,
  async run(argv, io) {
    const args = parse('bake', argv, {
      mesh: { type: 'string' },
      shape: { type: 'string' },
      output: { type: 'string', short: 'o' },
      size: { type: 'string' },
      preset: { type: 'string' },
      glb: { type: 'boolean' },
      padding: { type: 'string' },
      name: { type: 'string' },
      level: { type: 'string' },
    });
    if (args.values.help) return write(io.stdout, help + '\n').then(() => EXIT.ok);
    if (args.positionals.length !== 1) throw usageError('bake needs exactly one GRAPH file', 'bake');
    const output = str(args, 'output');
    if (!output) throw usageError('bake needs -o OUT', 'bake');
    const meshPath = str(args, 'mesh');
    const shape = str(args, 'shape');
    if ((meshPath === undefined) === (shape === undefined))
      throw usageError('bake needs either --mesh MODEL or --shape SHAPE', 'bake');
    if (shape !== undefined && !(SOLIDS as readonly string[]).includes(shape))
      throw usageError(`--shape must be one of ${SOLIDS.join(', ')} for a bake, got ${JSON.stringify(shape)}`, 'bake');
    const preset =
      str(args, 'preset') === undefined ? undefined : choice<PresetName>(args, 'preset', PRESET_NAMES, 'gltf', 'bake');
    if (!preset && !/\.glb$/i.test(output))
      throw usageError(`without --preset, -o names the .glb to write, got ${JSON.stringify(output)}`, 'bake');
    const width = squareSize(args, '2048', MAX, 'bake');
    const level = pngLevel(args, 6, 'bake');
    const paddingText = str(args, 'padding');
    const padding = paddingText === 'all' ? Infinity : paddingText === undefined ? undefined : Number(paddingText);
    if (padding !== undefined && !(padding === Infinity || (Number.isInteger(padding) && padding >= 0)))
      throw usageError(
        `--padding must be a whole number of texels or "all", got ${JSON.stringify(paddingText)}`,
        'bake',
      );
    const graph = args.positionals[0];
    const name = setName(str(args, 'name') ?? graphName(graph));
    const { file, doc, warnings } = await loadGraph(graph);
    for (const w of warnings) await write(io.stderr, formatDiagnostic(file, w) + '\n');
    let target: BakeTarget;
    if (meshPath !== undefined) {
      try {
        const read = await readMeshFile(meshPath);
        for (const w of read.warnings) await write(io.stderr, `${printable(meshPath)}: warning: ${printable(w)}\n`);
        target = { mesh: read.mesh };
      } catch (e) {
        if (e instanceof MeshError) throw new CliError(printable(`${meshPath}: ${e.message}`), EXIT.input, true);
        throw e;
      }
    } else target = { shape: shape as (typeof SOLIDS)[number] };
    openDevice();
    let result;
    try {
      result = await bake(doc, target, { size: width, name, preset, glb: args.values.glb === true, padding, level });
    } catch (e) {
      const { lines, code } = reportError(e, meshPath ?? file);
      throw new CliError(lines.join('\n'), code, true);
    }
    for (const w of result.warnings)
      await write(io.stderr, `${printable(meshPath ?? shape ?? '')}: warning: ${printable(w)}\n`);
    const folder = preset ? output : dirname(output);
    const paths = result.files.map((f) => (preset ? join(output, f.file) : output));
    try {
      mkdirSync(folder, { recursive: true });
      result.files.forEach((f, i) => writeFileSync(paths[i], f.bytes));
    } catch (e) {
      throw new CliError(`cannot write the bake into ${output}: ${(e as Error).message}`, EXIT.environment);
    }
    for (const p of paths) await write(io.stdout, `${p}\n`);
    return EXIT.ok;
  },
};
