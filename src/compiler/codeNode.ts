/**
 * Code nodes: a user's GLSL, one or more function definitions whose last one is the entry
 * point. Checked once per distinct text (an LRU cache keyed by the text, shared by every
 * compile in this JavaScript realm: targets, previews, recompiles, undo), then emitted with
 * every function it defines renamed to a generated name so user identifiers never reach
 * the global scope. The text is read by readCode.ts (linear in its length); the names it
 * uses are resolved by codeNames.ts: the library functions it calls are emitted for it,
 * and names it may not use are errors when it is compiled.
 */
import { parseInputAnnotations } from '../nodes/inputAnnotations';
import { portsOfSignature } from '../nodes/ports';
import type { ParamQualifier, Signature, SignatureParam } from '../nodes/signature';
import type { InputSpec } from '../nodes/types';
import { codeTextProblem } from '../graph/codeText';
import { codeNames } from './codeNames';
import { loopProblems } from './codeLoops';
import type { CodeProblem } from './codeProblem';
import type { CodeProgram, Expr, FunctionDef } from './codeSyntax';
import { LruCache } from './lruCache';
import { GlslSyntaxError, readCode } from './readCode';

export type { CodeProblem };

/** The largest code text a code node may hold, in UTF-16 code units (about bytes for GLSL): 2 MiB, some 60,000 lines. */
export const MAX_CODE_LENGTH = 2 * 1024 * 1024;

/** What the compiler needs to know about a code node's text. */
export type CodeAnalysis =
  | {
      readonly ok: true;
      /** The entry point: the last function defined. */
      readonly entry: Signature;
      /** Names of every function the text defines (renamed on emission). */
      readonly defined: readonly string[];
      /** Whether the text uses genType (then it is emitted once per concrete type). */
      readonly generic: boolean;
      /** shaders/ paths of the library functions it calls (function calls, not identifier matches), sorted. */
      readonly libraryCalls: readonly string[];
      /**
       * Names it may not use (codeNames.ts). They do not stop its ports from resolving, so
       * the editor keeps the node's wires while the user fixes them; compiling reports them.
       */
      readonly nameProblems: readonly CodeProblem[];
      /** Input metadata from the text's `// @input` lines (nodes/inputAnnotations.ts), by input name. */
      readonly inputSpecs: Readonly<Record<string, InputSpec>>;
      /** Where the names of its own functions are (definitions and calls), sorted by offset: renamedCode() replaces them. */
      readonly functionNames: readonly { readonly offset: number; readonly index: number }[];
    }
  | { readonly ok: false; readonly problems: readonly CodeProblem[] };

// Bounded by the text they hold (an analysis is small beside its text): 32 Mi code units, or 512 texts.
const analyses = new LruCache<CodeAnalysis>(512, 32 * 1024 * 1024);

/** Checks a code node's text: it must parse and hold nothing but function definitions (none called main). */
export function analyseCode(code: string): CodeAnalysis {
  const hit = analyses.get(code);
  if (hit) return hit;
  const result = analyseSafely(code);
  analyses.set(code, result, code.length);
  return result;
}

let reads = 0;

/** How many code texts have been read so far (a compile of a text already seen reads none): for tests and benchmarks. */
export function codeReadCount(): number {
  return reads;
}

/** analyse(), with an internal failure reported as one (naming it, never as a GLSL error). */
function analyseSafely(code: string): CodeAnalysis {
  try {
    return analyse(code);
  } catch (e) {
    const what = e instanceof Error ? `${e.name}: ${e.message.slice(0, 300)}` : String(e);
    return {
      ok: false,
      problems: [
        {
          code: 'code-internal',
          line: 1,
          message: `texgraph failed while checking this code (an internal error, not a mistake in the GLSL: ${what}); the last good picture is kept; please report it with the code`,
        },
      ],
    };
  }
}

function analyse(code: string): CodeAnalysis {
  if (code.length > MAX_CODE_LENGTH) {
    return {
      ok: false,
      problems: [
        {
          code: 'code-too-large',
          line: 1,
          message: `this code is ${sizeText(code.length)} (${countLines(code)} lines), more than the ${sizeText(MAX_CODE_LENGTH)} a code node may hold: split it into several code nodes`,
        },
      ],
    };
  }
  // Text a GLSL compiler would read differently from the checks (line continuations, lone
  // CRs, NUL): the checks below would not see what runs (graph/codeText.ts).
  const text = codeTextProblem(code);
  if (text) return { ok: false, problems: [{ code: 'code-forbidden', line: text.line, message: text.message }] };
  // The compiler owns #version and precision, and a #define could rewrite generated
  // identifiers, so no directives are allowed.
  const problems: CodeProblem[] = [];
  let line = 1;
  for (let at = 0; at <= code.length;) {
    const stop = code.indexOf('\n', at);
    const end = stop < 0 ? code.length : stop;
    const hash = /^[ \t\v\f\r]*#/.exec(code.slice(at, Math.min(end, at + 256)));
    if (hash) {
      const directive = code.slice(at, end).trim();
      problems.push({
        code: 'code-forbidden',
        line,
        message: `preprocessor directive "${directive.length > 80 ? `${directive.slice(0, 80)}...` : directive}" is not allowed in a code node: the compiler writes #version and precision; use a function or a constant inside a function instead`,
      });
    }
    if (stop < 0) break;
    at = stop + 1;
    line++;
  }
  if (problems.length) return { ok: false, problems };
  reads++;
  let program: CodeProgram;
  try {
    program = readCode(code);
  } catch (e) {
    if (!(e instanceof GlslSyntaxError)) throw e;
    return {
      ok: false,
      problems: [{ code: 'code-syntax', line: e.line, message: `${e.message} (column ${e.column})` }],
    };
  }
  const functions: FunctionDef[] = [];
  for (const statement of program.statements) {
    if (statement.kind === 'function') {
      if (statement.name === 'main') {
        problems.push({
          code: 'code-forbidden',
          line: statement.at.line,
          message: 'a code node may not define main(): the compiler writes main(); rename the function',
        });
      }
      functions.push(statement);
      continue;
    }
    const what = statement.what;
    problems.push({
      code: 'code-forbidden',
      line: statement.at.line,
      message: `${what} is not allowed in a code node, only function definitions: move it inside a function${what.startsWith('a uniform') ? ' or make it an `in` parameter so it becomes an input of the node' : ''}`,
    });
  }
  if (problems.length) return { ok: false, problems };
  if (functions.length === 0) return { ok: false, problems: [EMPTY] };
  const signatures = functions.map(signatureOf);
  const names = codeNames(program);
  const entry = signatures[signatures.length - 1];
  const notes = annotations(code, entry);
  // Unbounded loops and recursion, like forbidden names, keep the ports (and the wires) but fail the compile.
  const loops = loopProblems(program, signatures);
  const nameProblems =
    notes.problems.length || loops.length
      ? [...names.problems, ...notes.problems, ...loops].sort((a, b) => a.line - b.line)
      : names.problems;
  const defined = [...new Set(functions.map((f) => f.name))];
  const index = new Map(defined.map((name, i) => [name, i]));
  const functionNames = names.ownNames
    .map((n) => ({ offset: n.offset, index: index.get(n.name) as number }))
    .sort((a, b) => a.offset - b.offset);
  return {
    ok: true,
    entry,
    defined,
    generic: /\bgenType\b/.test(code),
    libraryCalls: names.libraryCalls,
    nameProblems,
    inputSpecs: notes.specs,
    functionNames,
  };
}

/** A function's signature as the node library describes ports (nodes/signature.ts). */
function signatureOf(fn: FunctionDef): Signature {
  const params: SignatureParam[] = [];
  for (const p of fn.params) {
    if (p.type.name === 'void' && !p.name) continue; // f(void)
    const qualifier: ParamQualifier = p.qualifiers.includes('inout')
      ? 'inout'
      : p.qualifiers.includes('out')
        ? 'out'
        : 'in';
    const size = p.array !== undefined ? p.array : p.type.array;
    const arraySize = size ? arrayLength(size) : undefined;
    params.push(
      arraySize === undefined
        ? { name: p.name, type: p.type.name, qualifier }
        : { name: p.name, type: p.type.name, qualifier, arraySize },
    );
  }
  return { name: fn.name, returnType: fn.returnType.name, params, line: fn.at.line };
}

function arrayLength(size: Expr): number | undefined {
  return size.kind === 'int' && /^\d+$/.test(size.text) ? Number.parseInt(size.text, 10) : undefined;
}

function sizeText(length: number): string {
  return length >= 1024 * 1024 ? `${(length / (1024 * 1024)).toFixed(1)} MiB` : `${Math.ceil(length / 1024)} KiB`;
}

function countLines(code: string): number {
  let n = 1;
  for (let i = code.indexOf('\n'); i >= 0; i = code.indexOf('\n', i + 1)) n++;
  return n;
}

/** The `// @input` annotations of the text that name inputs of its entry function; the others are problems at their lines. */
function annotations(code: string, entry: Signature): { specs: Record<string, InputSpec>; problems: CodeProblem[] } {
  const notes = parseInputAnnotations(code);
  const problems: CodeProblem[] = notes.problems.map((p) => ({
    code: 'code-annotation',
    line: p.line,
    message: p.message,
  }));
  const specs: Record<string, InputSpec> = {};
  const inputs = new Set(portsOfSignature(entry).inputs.map((p) => p.name));
  for (const [name, spec] of Object.entries(notes.specs)) {
    if (inputs.has(name)) specs[name] = spec;
    else
      problems.push({
        code: 'code-annotation',
        line: notes.lines[name],
        message: `@input annotation: ${entry.name}() has no input "${name}"; its inputs are ${[...inputs].join(', ') || 'none'}`,
      });
  }
  return { specs, problems };
}

const EMPTY: CodeProblem = {
  code: 'code-empty',
  line: 1,
  message: 'a code node needs at least one function definition; its last function is the node',
};

const emitted = new LruCache<string>(512, 32 * 1024 * 1024);

/**
 * The code's text with genType made concrete and every function it defines renamed to
 * `c<k>_<i>` (i: index in `defined`), declarations and calls alike. Everything else is
 * kept as written, comments and line breaks too, so line n of the result is line n of
 * the node's code.
 */
export function renamedCode(code: string, k: number, genType: string | null): string {
  const key = `${k}|${genType ?? ''}|${code}`;
  const hit = emitted.get(key);
  if (hit !== undefined) return hit;
  const analysis = analyseCode(code);
  if (!analysis.ok) throw new Error('renamedCode() called on code that failed analysis');
  let text = '';
  let at = 0;
  for (const { offset, index } of analysis.functionNames) {
    text += code.slice(at, offset) + `c${k}_${index}`;
    at = offset + analysis.defined[index].length;
  }
  text += code.slice(at);
  if (genType !== null) text = text.replace(/\bgenType\b/g, genType);
  emitted.set(key, text, key.length + text.length);
  return text;
}
