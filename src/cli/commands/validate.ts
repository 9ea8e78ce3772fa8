/** texgraph validate: parse, compile every output and node target, and check each with glslangValidator. */
import { compile } from '../../compiler/compile';
import { mapGlslLog } from '../../compiler/mapGlslLog';
import { resolvePorts } from '../../compiler/resolvePorts';
import type { CompileOptions, CompileTarget } from '../../compiler/types';
import type { Diagnostic } from '../../graph/diagnostic';
import {
  GROUP_OUTPUT_TYPE,
  GROUP_TYPE,
  OUTPUT_TYPE,
  type GraphDocument,
  type NodeInstance,
  type Scope,
} from '../../graph/types';
import { validateGlsl, type GlslValidation } from '../../node/glslang';
import { parse } from '../args';
import type { Command } from '../command';
import { CliError, EXIT, usageError } from '../exitCodes';
import { formatDiagnostic } from '../formatDiagnostic';
import { write } from '../io';
import { loadGraph } from '../loadGraph';
import { printable } from '../printable';

const help = `Usage: texgraph validate GRAPH...

For each GRAPH file: parses it, compiles the graph output (fragment and displacement
vertex stage) and every output port of every node (inside groups too), and checks
each shader with glslangValidator, the Khronos reference compiler. Problems go to
stderr, one per line, naming the file, the JSON path, the node and the port; a line
"FILE: ok (N shaders)" goes to stdout for each valid file.

Options:
  -h, --help   this help

Exit codes: 0 all valid, 1 any error, 2 usage, 3 glslangValidator is missing.`;

/** One shader to check: a compile request and how to name it. */
interface Check {
  readonly label: string;
  readonly options: CompileOptions;
}

/** Every output port of every node reachable from the root, each group definition visited once. */
export function validationChecks(doc: GraphDocument): Check[] {
  const checks: Check[] = [
    { label: 'the graph output', options: { target: { kind: 'output' } } },
    { label: 'the graph displacement (vertex stage)', options: { target: { kind: 'output' }, stage: 'vertex' } },
  ];
  const seenGroups = new Set<string>();
  const visit = (nodes: readonly NodeInstance[], scope: Scope, path: readonly string[]) => {
    for (const node of nodes) {
      if (node.type === OUTPUT_TYPE || node.type === GROUP_OUTPUT_TYPE) continue;
      const ports = resolvePorts(node, doc, scope);
      // Unresolvable nodes are reported by the graph-output compile; no target to add.
      if (!ports.ok) continue;
      for (const out of ports.ports.outputs) {
        const target: CompileTarget = { kind: 'node', node: node.id, port: out.name, ...(path.length ? { path } : {}) };
        checks.push({ label: `node "${[...path, node.id].join('/')}" port "${out.name}"`, options: { target } });
      }
      if (node.type === GROUP_TYPE && node.group && doc.groups[node.group] && !seenGroups.has(node.group)) {
        seenGroups.add(node.group);
        visit(doc.groups[node.group].nodes, { kind: 'group', id: node.group }, [...path, node.id]);
      }
    }
  };
  visit(doc.nodes, { kind: 'root' }, []);
  return checks;
}

function glslang(source: string, stage: 'frag' | 'vert'): GlslValidation {
  try {
    return validateGlsl(source, stage);
  } catch (e) {
    throw new CliError(e instanceof Error ? e.message : String(e), EXIT.environment);
  }
}

/** The problems of one file's checks, deduplicated (one broken node breaks every target downstream). */
function validateDocument(file: string, doc: GraphDocument): { lines: string[]; errors: number; shaders: number } {
  const lines = new Set<string>();
  let errors = 0;
  let shaders = 0;
  for (const check of validationChecks(doc)) {
    const result = compile(doc, check.options);
    const found: Diagnostic[] = [...result.diagnostics];
    if (result.source) {
      shaders++;
      const verdict = glslang(result.source, check.options.stage === 'vertex' ? 'vert' : 'frag');
      if (!verdict.ok) {
        const mapped = mapGlslLog(verdict.log, result);
        found.push(
          ...(mapped.length ? mapped : [{ severity: 'error' as const, code: 'glsl', message: verdict.log.trim() }]).map(
            (d) => ({ ...d, message: `${check.label}: glslangValidator: ${d.message}` }),
          ),
        );
      }
    }
    for (const d of found) {
      const line = formatDiagnostic(file, d);
      if (lines.has(line)) continue;
      lines.add(line);
      if (d.severity === 'error') errors++;
    }
  }
  return { lines: [...lines], errors, shaders };
}

/** `texgraph validate`. */
export const validateCommand: Command = {
  name: 'validate',
  summary: 'check graphs: parse, compile every output and node, run glslangValidator',
  help,
  async run(argv, io) {
    const args = parse('validate', argv, {});
    if (args.values.help) return write(io.stdout, help + '\n').then(() => EXIT.ok);
    if (args.positionals.length === 0) throw usageError('validate needs at least one GRAPH file', 'validate');
    let failed = false;
    for (const path of args.positionals) {
      let loaded;
      try {
        loaded = await loadGraph(path);
      } catch (e) {
        if (!(e instanceof CliError) || e.exitCode !== EXIT.input) throw e;
        await write(io.stderr, printable(e.message) + '\n');
        failed = true;
        continue;
      }
      const { lines, errors, shaders } = validateDocument(loaded.file, loaded.doc);
      for (const w of loaded.warnings) await write(io.stderr, formatDiagnostic(loaded.file, w) + '\n');
      for (const line of lines) await write(io.stderr, line + '\n');
      if (errors) failed = true;
      else await write(io.stdout, `${loaded.file}: ok (${shaders} shaders)\n`);
    }
    return failed ? EXIT.input : EXIT.ok;
  },
};
