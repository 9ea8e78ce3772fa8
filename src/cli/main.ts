/**
 * The texgraph command: `texgraph COMMAND [options]`. Results go to stdout, problems to
 * stderr; user errors print a message (file, node, port, JSON path) and no stack trace.
 */
import { closeSharedDevice } from '../node/sharedDevice';
import type { Command } from './command';
import { bakeCommand } from './commands/bake';
import { compileCommand } from './commands/compile';
import { goldenCommand } from './commands/golden';
import { exportCommand } from './commands/export';
import { renderCommand } from './commands/render';
import { sampleCommand } from './commands/sample';
import { validateCommand } from './commands/validate';
import { EXIT, type ExitCode } from './exitCodes';
import { write, type CliIo } from './io';
import { reportError } from './reportError';
import { printable } from './printable';

const commands: readonly Command[] = [
  validateCommand,
  compileCommand,
  renderCommand,
  exportCommand,
  bakeCommand,
  sampleCommand,
  goldenCommand,
];

const help = `Usage: texgraph COMMAND [options]

Procedural textures from texgraph node graphs, headless (Mesa EGL, llvmpipe).

Commands:
${commands.map((c) => `  ${c.name.padEnd(10)} ${c.summary}`).join('\n')}

Run \`texgraph COMMAND --help\` for a command's options.

Exit codes:
  0  success
  1  the input is wrong: graph, GLSL or point errors, golden mismatches, unreadable files
  2  usage: unknown command or option, bad or missing option value
  3  the environment: no Mesa EGL renderer or glslangValidator, an output cannot be written`;

/** Runs one command line; resolves to the exit code. */
export async function main(argv: readonly string[], io: CliIo): Promise<ExitCode> {
  const [name, ...rest] = argv;
  try {
    if (name === undefined || name === '--help' || name === '-h' || name === 'help') {
      await write(name === undefined ? io.stderr : io.stdout, help + '\n');
      return name === undefined ? EXIT.usage : EXIT.ok;
    }
    const command = commands.find((c) => c.name === name);
    if (!command) {
      await write(
        io.stderr,
        `texgraph: unknown command "${printable(name, true)}"; commands: ${commands.map((c) => c.name).join(', ')}\nRun \`texgraph --help\` for usage.\n`,
      );
      return EXIT.usage;
    }
    return await command.run(rest, io);
  } catch (e) {
    const { lines, code } = reportError(e);
    await write(io.stderr, lines.join('\n') + '\n');
    return code;
  } finally {
    closeSharedDevice();
  }
}
