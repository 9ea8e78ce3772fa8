/** Command-line parsing on node:util parseArgs, with errors as usage errors. */
import { parseArgs, type ParseArgsConfig } from 'node:util';
import { usageError } from './exitCodes';

type Options = NonNullable<ParseArgsConfig['options']>;

/** Parsed options (strings and booleans) and positionals. */
export interface ParsedArgs {
  readonly values: Record<string, string | boolean | string[] | undefined>;
  readonly positionals: string[];
}

/** Parses `argv` for `command`; unknown options and missing values become usage errors. */
export function parse(command: string, argv: readonly string[], options: Options): ParsedArgs {
  try {
    const { values, positionals } = parseArgs({
      args: [...argv],
      options: { ...options, help: { type: 'boolean', short: 'h' } },
      allowPositionals: true,
      strict: true,
    });
    return { values: values as ParsedArgs['values'], positionals };
  } catch (e) {
    // parseArgs words its errors well; drop its advice about "--" for positionals starting with "-".
    const message = (e instanceof Error ? e.message : String(e)).replace(/\. To specify a positional argument.*$/s, '');
    throw usageError(message, command);
  }
}

/** A string option's value, or undefined. */
export function str(args: ParsedArgs, name: string): string | undefined {
  const v = args.values[name];
  return typeof v === 'string' ? v : undefined;
}

/** A finite number option, or `fallback` when absent. */
export function num(args: ParsedArgs, name: string, fallback: number, command: string): number {
  const v = str(args, name);
  if (v === undefined) return fallback;
  const n = Number(v);
  if (v.trim() === '' || !Number.isFinite(n)) throw usageError(`--${name} must be a number, got "${v}"`, command);
  return n;
}

/** One of `choices`, or `fallback` when absent. */
export function choice<T extends string>(
  args: ParsedArgs,
  name: string,
  choices: readonly T[],
  fallback: T,
  command: string,
): T {
  const v = str(args, name);
  if (v === undefined) return fallback;
  if (!(choices as readonly string[]).includes(v))
    throw usageError(`--${name} must be one of ${choices.join(', ')}; got "${v}"`, command);
  return v as T;
}

/** WxH (or a single N for NxN) as whole numbers from 1 to `max`. */
export function size(text: string, max: number, command: string): [number, number] {
  const m = /^(\d+)(?:x(\d+))?$/i.exec(text.trim());
  const w = m ? Number(m[1]) : NaN;
  const h = m ? Number(m[2] ?? m[1]) : NaN;
  if (!m || w < 1 || h < 1 || w > max || h > max)
    throw usageError(
      `--size must be WIDTHxHEIGHT with whole numbers from 1 to ${max} (e.g. 1024x1024), got "${text}"`,
      command,
    );
  return [w, h];
}

/** A square --size (N or NxN, `fallback` when absent) as its edge. */
export function squareSize(args: ParsedArgs, fallback: string, max: number, command: string): number {
  const [width, height] = size(str(args, 'size') ?? fallback, max, command);
  if (width !== height) throw usageError(`--size must be square (N or NxN), got ${width}x${height}`, command);
  return width;
}

/** --level: a PNG compression level, a whole number from 0 to 9 (`fallback` when absent). */
export function pngLevel(args: ParsedArgs, fallback: number, command: string): number {
  const level = num(args, 'level', fallback, command);
  if (!Number.isInteger(level) || level < 0 || level > 9)
    throw usageError(`--level must be a whole number from 0 to 9, got ${level}`, command);
  return level;
}
