/**
 * Code nodes: a user's GLSL, one or more function definitions whose last one is the entry
 * point. Checked once per distinct text (cached), then emitted with every function it
 * defines renamed to a generated name so user identifiers never reach the global scope.
 * The names it uses are resolved from the parse (codeNames.ts): the library functions it
 * calls are emitted for it, and names it may not use are errors when it is compiled.
 */
import { generate, parser } from '@shaderfrog/glsl-parser/index.js';
import type { DeclarationStatementNode, DeclaratorListNode, Program } from '@shaderfrog/glsl-parser/ast';
import { renameFunction } from '@shaderfrog/glsl-parser/parser/utils.js';
import { parseInputAnnotations } from '../nodes/inputAnnotations';
import { portsOfSignature } from '../nodes/ports';
import { parseFunctions, type Signature } from '../nodes/signature';
import type { InputSpec } from '../nodes/types';
import { codeTextProblem } from '../graph/codeText';
import { codeNames } from './codeNames';
import { loopProblems } from './codeLoops';
import type { CodeProblem } from './codeProblem';

export type { CodeProblem };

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
    }
  | { readonly ok: false; readonly problems: readonly CodeProblem[] };

const analyses = new Map<string, CodeAnalysis>();
const CACHE_LIMIT = 512;

/** Checks a code node's text: it must parse and hold nothing but function definitions (none called main). */
export function analyseCode(code: string): CodeAnalysis {
  const hit = analyses.get(code);
  if (hit) return hit;
  const result = analyse(code);
  if (analyses.size >= CACHE_LIMIT) analyses.clear();
  analyses.set(code, result);
  return result;
}

function analyse(code: string): CodeAnalysis {
  // Text a GLSL compiler would read differently from the parser (line continuations, lone
  // CRs, NUL): the checks below would not see what runs (graph/codeText.ts).
  const text = codeTextProblem(code);
  if (text) return { ok: false, problems: [{ code: 'code-forbidden', line: text.line, message: text.message }] };
  // The parser would keep directives as opaque lines; the compiler owns #version and
  // precision, and a #define could rewrite generated identifiers, so none are allowed.
  const problems: CodeProblem[] = [];
  code.split('\n').forEach((text, i) => {
    if (/^\s*#/.test(text)) {
      problems.push({ code: 'code-forbidden', line: i + 1, message: `preprocessor directive "${text.trim()}" is not allowed in a code node: the compiler writes #version and precision; use a function or a constant inside a function instead` });
    }
  });
  if (problems.length) return { ok: false, problems };
  if (!code.replace(/\/\*[\s\S]*?\*\//g, '').replace(/\/\/[^\n]*/g, '').trim()) return { ok: false, problems: [EMPTY] };
  const parsed = parseFunctions(code);
  if (!parsed.ok) {
    return { ok: false, problems: [{ code: 'code-syntax', line: parsed.error.line, message: `GLSL syntax error at column ${parsed.error.column}: ${parsed.error.message}` }] };
  }
  for (const statement of parsed.program.program) {
    if (statement.type === 'function') {
      if (statement.prototype.header.name.identifier === 'main') {
        problems.push({ code: 'code-forbidden', line: lineOf(statement), message: 'a code node may not define main(): the compiler writes main(); rename the function' });
      }
      continue;
    }
    const what = statement.type === 'declaration_statement' ? describeDeclaration(statement) : 'a preprocessor directive';
    problems.push({ code: 'code-forbidden', line: lineOf(statement), message: `${what} is not allowed in a code node, only function definitions: move it inside a function${what.startsWith('a uniform') ? ' or make it an `in` parameter so it becomes an input of the node' : ''}` });
  }
  if (problems.length) return { ok: false, problems };
  const functions = parsed.functions;
  if (functions.length === 0) return { ok: false, problems: [EMPTY] };
  const names = codeNames(parsed.program);
  const entry = functions[functions.length - 1];
  const notes = annotations(code, entry);
  // Unbounded loops and recursion, like forbidden names, keep the ports (and the wires) but fail the compile.
  const loops = loopProblems(parsed.program, functions);
  const nameProblems = notes.problems.length || loops.length ? [...names.problems, ...notes.problems, ...loops].sort((a, b) => a.line - b.line) : names.problems;
  return { ok: true, entry, defined: [...new Set(functions.map((f) => f.name))], generic: /\bgenType\b/.test(code), libraryCalls: names.libraryCalls, nameProblems, inputSpecs: notes.specs };
}

/** The `// @input` annotations of the text that name inputs of its entry function; the others are problems at their lines. */
function annotations(code: string, entry: Signature): { specs: Record<string, InputSpec>; problems: CodeProblem[] } {
  const notes = parseInputAnnotations(code);
  const problems: CodeProblem[] = notes.problems.map((p) => ({ code: 'code-annotation', line: p.line, message: p.message }));
  const specs: Record<string, InputSpec> = {};
  const inputs = new Set(portsOfSignature(entry).inputs.map((p) => p.name));
  for (const [name, spec] of Object.entries(notes.specs)) {
    if (inputs.has(name)) specs[name] = spec;
    else problems.push({ code: 'code-annotation', line: notes.lines[name], message: `@input annotation: ${entry.name}() has no input "${name}"; its inputs are ${[...inputs].join(', ') || 'none'}` });
  }
  return { specs, problems };
}

const EMPTY: CodeProblem = { code: 'code-empty', line: 1, message: 'a code node needs at least one function definition; its last function is the node' };

function lineOf(node: { location?: { start: { line: number } } }): number {
  return node.location?.start.line ?? 1;
}

function describeDeclaration(statement: DeclarationStatementNode): string {
  const decl = statement.declaration;
  // The typings say function_header; the parser produces function_prototype.
  switch (decl.type as string) {
    case 'precision':
      return 'a precision statement';
    case 'interface_declarator':
      return 'an interface block';
    case 'function_prototype':
    case 'function_header':
      return 'a function prototype';
    case 'qualifier_declarator':
      return 'a global qualifier declaration';
    case 'declarator_list': {
      const type = (decl as DeclaratorListNode).specified_type;
      const qualifiers = (type.qualifiers ?? []).map((q) => (q as { token?: string }).token ?? '');
      if (type.specifier.specifier.type === 'struct') return 'a struct declaration';
      if (qualifiers.includes('uniform')) return 'a uniform declaration';
      if (qualifiers.includes('in') || qualifiers.includes('out')) return 'a shader input/output declaration';
      return 'a global variable';
    }
    default:
      return 'a global declaration';
  }
}

const emitted = new Map<string, string>();

/**
 * The code's text with genType made concrete and every function it defines renamed to
 * `c<k>_<i>` (i: index in `defined`), declarations and calls alike. Comments and line
 * breaks are kept, so line n of the result is line n of the node's code.
 */
export function renamedCode(code: string, defined: readonly string[], k: number, genType: string | null): string {
  const key = `${k}|${genType ?? ''}|${code}`;
  const hit = emitted.get(key);
  if (hit !== undefined) return hit;
  const concrete = genType === null ? code : code.replace(/\bgenType\b/g, genType);
  const program: Program = parser.parse(concrete, { quiet: true });
  const functions = program.scopes[0].functions;
  // Only names the code defines: the scope also lists calls to library functions.
  defined.forEach((name, i) => {
    const overloads = functions[name];
    if (overloads) renameFunction(overloads, `c${k}_${i}`);
  });
  const text = generate(program);
  if (emitted.size >= CACHE_LIMIT) emitted.clear();
  emitted.set(key, text);
  return text;
}
