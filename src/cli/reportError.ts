/** Turns a thrown value into stderr lines and an exit code: user errors without stacks. */
import { TexgraphError } from '../node/TexgraphError';
import { WriteError } from '../node/writeErrors';
import { CliError, EXIT, type ExitCode } from './exitCodes';
import { formatDiagnostic } from './formatDiagnostic';
import { printable } from './printable';

/** Lines for stderr and the exit code for `error`, raised while working on `file` (if any). */
export function reportError(error: unknown, file?: string): { lines: string[]; code: ExitCode } {
  // Messages quote user input (file names, ids, option values): printable, line breaks kept.
  if (error instanceof CliError)
    return { lines: [printable(error.located ? error.message : `texgraph: ${error.message}`)], code: error.exitCode };
  // A file or folder that cannot be written is the environment's fault, whoever raised it.
  if (error instanceof WriteError) return { lines: [printable(`texgraph: ${error.message}`)], code: EXIT.environment };
  if (error instanceof TexgraphError) {
    const lines = error.diagnostics.length
      ? error.diagnostics.map((d) => formatDiagnostic(file ?? 'texgraph', d))
      : [printable(`${file ?? 'texgraph'}: ${error.message}`)];
    return { lines, code: EXIT.input };
  }
  // Anything else is a bug in texgraph: say so, and keep the stack for the report.
  const detail =
    error instanceof Error
      ? process.env.TEXGRAPH_DEBUG
        ? (error.stack ?? error.message)
        : error.message
      : String(error);
  return {
    lines: [
      `texgraph: internal error: ${printable(detail)}`,
      ...(process.env.TEXGRAPH_DEBUG ? [] : ['(set TEXGRAPH_DEBUG=1 for the stack trace, and please report it)']),
    ],
    code: EXIT.environment,
  };
}
