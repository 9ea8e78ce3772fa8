/** texgraph compile: the fragment (or vertex) shader of a graph, as GLSL, Shadertoy code or JSON. */
import { compile } from '../../compiler/compile';
import { writeFileAtomic } from '../../node/atomicOutput';
import { choice, parse, str } from '../args';
import type { Command } from '../command';
import { CliError, EXIT, usageError } from '../exitCodes';
import { formatDiagnostic } from '../formatDiagnostic';
import { write } from '../io';
import { loadGraph } from '../loadGraph';
import { parseTarget } from '../parseTarget';
import { toShadertoy } from '../shadertoy';

const help = `Usage: texgraph compile GRAPH [--target NODE[:PORT]] [--stage fragment|vertex] [--format glsl|shadertoy|json] [-o FILE]

Prints the GLSL ES 3.00 shader the compiler makes from GRAPH (the same source the
browser and the headless renderer run).

Options:
  --target NODE[:PORT]   a node's output instead of the graph output; GROUP/NODE[:PORT]
                         reaches into group instances (default: the graph output)
  --stage STAGE          fragment (default), or vertex: the displacement stage
  --format FORMAT        glsl (default); shadertoy: a mainImage() version to paste into a
                         Shadertoy Image tab (parameters become constants);
                         json: the whole compile result (source, uniforms, nodeLines)
  -o, --output FILE      write to FILE instead of stdout
  -h, --help             this help

Exit codes: 0 ok, 1 graph errors (listed on stderr), 2 usage, 3 environment.`;

/** `texgraph compile`. */
export const compileCommand: Command = {
  name: 'compile',
  summary: 'print the shader source of a graph (GLSL, Shadertoy or JSON)',
  help,
  async run(argv, io) {
    const args = parse('compile', argv, {
      target: { type: 'string' },
      stage: { type: 'string' },
      format: { type: 'string' },
      output: { type: 'string', short: 'o' },
    });
    if (args.values.help) return write(io.stdout, help + '\n').then(() => EXIT.ok);
    if (args.positionals.length !== 1)
      throw usageError(`compile takes one GRAPH file, got ${args.positionals.length}`, 'compile');
    const target = parseTarget(str(args, 'target'), 'compile');
    const stage = choice(args, 'stage', ['fragment', 'vertex'] as const, 'fragment', 'compile');
    const format = choice(args, 'format', ['glsl', 'shadertoy', 'json'] as const, 'glsl', 'compile');
    if (format === 'shadertoy' && stage === 'vertex')
      throw usageError('--format shadertoy is for the fragment stage (Shadertoy has no vertex stage)', 'compile');
    const { file, doc, warnings } = await loadGraph(args.positionals[0]);
    for (const w of warnings) await write(io.stderr, formatDiagnostic(file, w) + '\n');
    const result = compile(doc, { target, stage });
    const errors = result.diagnostics.filter((d) => d.severity === 'error');
    for (const d of result.diagnostics)
      if (d.severity === 'warning') await write(io.stderr, formatDiagnostic(file, d) + '\n');
    if (errors.length || !result.source)
      throw new CliError(
        errors.map((d) => formatDiagnostic(file, d)).join('\n') || `${file}: the graph did not compile`,
        EXIT.input,
        true,
      );
    const text =
      format === 'glsl'
        ? result.source
        : format === 'shadertoy'
          ? toShadertoy(result)
          : JSON.stringify(result, null, 2) + '\n';
    const output = str(args, 'output');
    if (output === undefined) await write(io.stdout, text);
    else {
      try {
        await writeFileAtomic(output, text);
      } catch (e) {
        throw new CliError((e as Error).message, EXIT.environment);
      }
    }
    return EXIT.ok;
  },
};
