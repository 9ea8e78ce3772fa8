/**
 * Input metadata written in a code node's own GLSL, one line comment per input:
 *
 *   // @input gain default=0.5 min=0 softMax=1 widget=slider
 *   // @input p implicit=position
 *   // @input period default=[4,4,4] min=1 max=65536 step=1 widget=vector
 *
 * A library node's definition carries this metadata (InputSpec) beside its GLSL; a code
 * node has only its text, so the text carries it: slider ranges, defaults, widgets and
 * implicit coordinates survive "Edit as code", copy/paste and files with no change to the
 * document format, and a user can add or edit them like any other line. Values are JSON
 * literals (bare words stand for strings); unknown keys and bad values are reported at
 * their line.
 */
import type { ParamValue } from '../graph/types';
import type { InputSpec, Widget } from './types';

/** A problem with an annotation, at a 1-based line of the code. */
export interface AnnotationProblem {
  readonly line: number;
  readonly message: string;
}

/** The specs the annotations give, by input name, and the lines they are on. */
export interface InputAnnotations {
  readonly specs: Readonly<Record<string, InputSpec>>;
  readonly lines: Readonly<Record<string, number>>;
  readonly problems: readonly AnnotationProblem[];
}

const LINE = /^\s*\/\/\s*@input\b(.*)$/;
const WIDGETS: readonly Widget[] = ['slider', 'number', 'vector', 'color', 'toggle', 'seed', 'ramp', 'enum'];
const IMPLICIT: readonly string[] = ['position', 'uv', 'normal'];
const NUMBER_KEYS = ['min', 'max', 'softMin', 'softMax', 'step'] as const;
/** Keys in the order they are written. */
const KEYS = ['default', ...NUMBER_KEYS, 'widget', 'options', 'paramOnly', 'implicit'] as const;
type Key = (typeof KEYS)[number];

/** Reads every `// @input` line of a code node's text. */
export function parseInputAnnotations(code: string): InputAnnotations {
  const specs: Record<string, InputSpec> = {};
  const lines: Record<string, number> = {};
  const problems: AnnotationProblem[] = [];
  code.split('\n').forEach((text, i) => {
    const m = LINE.exec(text);
    if (!m) return;
    const line = i + 1;
    const fail = (message: string) => problems.push({ line, message: `@input annotation: ${message}` });
    const tokens = splitTokens(m[1].trim());
    if (tokens === null) return fail('a bracket or quote is not closed; values are JSON, e.g. default=[0,0,1]');
    const name = tokens.shift();
    if (!name || !/^[A-Za-z_]\w*$/.test(name))
      return fail('write the input name after @input, e.g. "// @input gain min=0 max=1"');
    if (name in specs)
      return fail(`input "${name}" is annotated twice (also at line ${lines[name]}); merge the two lines`);
    const spec: Record<string, unknown> = {};
    for (const token of tokens) {
      const eq = token.indexOf('=');
      const key = eq > 0 ? token.slice(0, eq) : token;
      if (!(KEYS as readonly string[]).includes(key))
        return fail(`"${key}" is not an input setting; use ${KEYS.join(', ')} as key=value`);
      if (eq < 0) return fail(`"${key}" needs a value, e.g. ${key}=${example(key as Key)}`);
      const value = readValue(token.slice(eq + 1));
      const problem = checkValue(key as Key, value);
      if (problem) return fail(`${key} of "${name}" ${problem}`);
      spec[key] = value;
    }
    specs[name] = spec as InputSpec;
    lines[name] = line;
  });
  return { specs, lines, problems };
}

/** The annotation line for an input's spec (the keys parseInputAnnotations reads), or null when it says nothing. */
export function formatInputAnnotation(name: string, spec: InputSpec): string | null {
  const parts: string[] = [];
  for (const key of KEYS) {
    const value = spec[key];
    if (value === undefined) continue;
    parts.push(`${key}=${typeof value === 'string' && /^\w+$/.test(value) ? value : JSON.stringify(value)}`);
  }
  return parts.length ? `// @input ${name} ${parts.join(' ')}` : null;
}

/** Whitespace-separated tokens, keeping JSON strings, arrays and objects whole; null when one is not closed. */
function splitTokens(text: string): string[] | null {
  const out: string[] = [];
  let current = '';
  let depth = 0;
  let quoted = false;
  for (let i = 0; i < text.length; i++) {
    const ch = text[i];
    if (quoted) {
      current += ch;
      if (ch === '\\') current += text[++i] ?? '';
      else if (ch === '"') quoted = false;
      continue;
    }
    if (ch === '"') quoted = true;
    else if (ch === '[' || ch === '{') depth++;
    else if (ch === ']' || ch === '}') depth--;
    else if (/\s/.test(ch) && depth === 0) {
      if (current) out.push(current);
      current = '';
      continue;
    }
    current += ch;
  }
  if (quoted || depth !== 0) return null;
  if (current) out.push(current);
  return out;
}

function readValue(text: string): unknown {
  try {
    return JSON.parse(text);
  } catch {
    return text; // a bare word: widget=slider
  }
}

function checkValue(key: Key, value: unknown): string | null {
  switch (key) {
    case 'default':
      return isParamValue(value)
        ? null
        : 'must be a number, true/false, a word, a list of numbers like [0,0,1] or a ramp object';
    case 'widget':
      return WIDGETS.includes(value as Widget) ? null : `must be one of ${WIDGETS.join(', ')}`;
    case 'implicit':
      return IMPLICIT.includes(value as string) ? null : `must be one of ${IMPLICIT.join(', ')}`;
    case 'paramOnly':
      return typeof value === 'boolean' ? null : 'must be true or false';
    case 'options':
      return Array.isArray(value) &&
        value.every(
          (o) => typeof o === 'object' && o !== null && typeof o.value === 'number' && typeof o.label === 'string',
        )
        ? null
        : 'must be a list like [{"value":0,"label":"Linear"}]';
    default:
      return typeof value === 'number' && Number.isFinite(value) ? null : 'must be a number';
  }
}

function isParamValue(v: unknown): v is ParamValue {
  if (typeof v === 'number') return Number.isFinite(v);
  if (typeof v === 'boolean' || typeof v === 'string') return true;
  if (Array.isArray(v)) return v.every((x) => typeof x === 'number' && Number.isFinite(x));
  if (typeof v !== 'object' || v === null) return false;
  const ramp = v as { interpolation?: unknown; stops?: unknown };
  return (
    ['linear', 'constant', 'smooth'].includes(ramp.interpolation as string) &&
    Array.isArray(ramp.stops) &&
    ramp.stops.every(
      (s: { pos?: unknown; color?: unknown }) =>
        typeof s?.pos === 'number' &&
        Array.isArray(s.color) &&
        s.color.length === 4 &&
        s.color.every((c) => typeof c === 'number'),
    )
  );
}

function example(key: Key): string {
  switch (key) {
    case 'default':
      return '0.5';
    case 'widget':
      return 'slider';
    case 'implicit':
      return 'position';
    case 'paramOnly':
      return 'true';
    case 'options':
      return '[{"value":0,"label":"Linear"}]';
    default:
      return '1';
  }
}
