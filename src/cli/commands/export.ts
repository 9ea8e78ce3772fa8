/** texgraph export: a graph's material as a texture set for one engine (PNG maps, extras, optionally a GLB). */
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { PRESET_NAMES, PRESETS, setName, type PresetName } from '../../export/index';
import { exportSet } from '../../node/exportSet';
import { choice, parse, pngLevel, squareSize, str } from '../args';
import type { Command } from '../command';
import { CliError, EXIT, usageError } from '../exitCodes';
import { formatDiagnostic } from '../formatDiagnostic';
import { write } from '../io';
import { graphName, loadGraph } from '../loadGraph';
import { openDevice } from '../openDevice';
import { reportError } from '../reportError';

const MAX = 8192;

const help = `Usage: texgraph export GRAPH -o DIR [--preset NAME] [--size N] [--tileable] [--name NAME]

Renders GRAPH's material (the Output node's base colour, roughness, metallic, normal,
height, occlusion, emission and opacity) headless into a texture set in DIR, created when
missing, with the file names and channel packing of one engine. Each written file is
listed on stdout. Colours are sRGB-encoded PNGs, data maps linear; see docs/materials.md.

Presets:
${PRESET_NAMES.map((p) => `  ${p.padEnd(10)} ${PRESETS[p].description}`).join('\n')}

Options:
  -o, --output DIR   the folder to write into
  --preset NAME      one of the presets above (default gltf)
  --size N           width and height of every map, up to ${MAX} (default 1024)
  --tileable         make every map repeat seamlessly (the slice is cross-faded with its
                     copies shifted by one period over the last half of each axis)
  --glb              also write NAME.glb: the glTF material on a plane (repeating twice
                     each way when tileable) with its maps embedded
  --name NAME        the set's name in file names (default: GRAPH's file name)
  --level N          PNG compression level 0-9 (default 6)
  -h, --help         this help

Exit codes: 0 ok, 1 graph or GLSL errors, 2 usage, 3 environment (no Mesa EGL renderer,
cannot write the output).`;

/** `texgraph export`. */
export const exportCommand: Command = {
  name: 'export',
  summary: "export a graph's material as a texture set for glTF, Godot, Unity, Unreal, Blender",
  help,
  async run(argv, io) {
    const args = parse('export', argv, {
      output: { type: 'string', short: 'o' },
      preset: { type: 'string' },
      size: { type: 'string' },
      tileable: { type: 'boolean' },
      glb: { type: 'boolean' },
      name: { type: 'string' },
      level: { type: 'string' },
    });
    if (args.values.help) return write(io.stdout, help + '\n').then(() => EXIT.ok);
    if (args.positionals.length !== 1) throw usageError('export needs exactly one GRAPH file', 'export');
    const output = str(args, 'output');
    if (!output) throw usageError('export needs -o DIR', 'export');
    const preset = choice<PresetName>(args, 'preset', PRESET_NAMES, 'gltf', 'export');
    const width = squareSize(args, '1024', MAX, 'export');
    const level = pngLevel(args, 6, 'export');
    const graph = args.positionals[0];
    const name = setName(str(args, 'name') ?? graphName(graph));
    const { file, doc, warnings } = await loadGraph(graph);
    for (const w of warnings) await write(io.stderr, formatDiagnostic(file, w) + '\n');
    openDevice();
    let files;
    try {
      files = await exportSet(doc, {
        preset,
        size: width,
        name,
        tileable: args.values.tileable === true,
        level,
        glb: args.values.glb === true,
      });
    } catch (e) {
      const { lines, code } = reportError(e, file);
      throw new CliError(lines.join('\n'), code, true);
    }
    try {
      mkdirSync(output, { recursive: true });
      for (const f of files) writeFileSync(join(output, f.file), f.bytes);
    } catch (e) {
      throw new CliError(`cannot write the texture set into ${output}: ${(e as Error).message}`, EXIT.environment);
    }
    for (const f of files) await write(io.stdout, `${join(output, f.file)}\n`);
    return EXIT.ok;
  },
};
