/**
 * Function signatures read from GLSL with @shaderfrog/glsl-parser: the source of truth
 * for a node's ports (docs/architecture.md, "The compiler contract": ports come from the GLSL itself).
 */
import { parser } from '@shaderfrog/glsl-parser/index.js';
import type { AstNode, FunctionNode, ParameterDeclarationNode, Program } from '@shaderfrog/glsl-parser/ast';

/** How a parameter is passed. */
export type ParamQualifier = 'in' | 'out' | 'inout';

/** One parameter of a function signature. */
export interface SignatureParam {
  readonly name: string;
  /** GLSL type name; 'genType' for a generic parameter. */
  readonly type: string;
  readonly qualifier: ParamQualifier;
  /** Array length for array parameters (vec4 colors[16] -> 16). */
  readonly arraySize?: number;
}

/** A parsed function signature. */
export interface Signature {
  readonly name: string;
  /** 'void' when the function returns nothing. */
  readonly returnType: string;
  readonly params: readonly SignatureParam[];
  /** 1-based line of the function header in the parsed text. */
  readonly line: number;
}

/** A GLSL syntax error with its 1-based position. */
export interface GlslSyntaxProblem {
  readonly message: string;
  readonly line: number;
  readonly column: number;
}

export type ParseFunctionsResult =
  | { readonly ok: true; readonly program: Program; readonly functions: readonly Signature[] }
  | { readonly ok: false; readonly error: GlslSyntaxProblem };

// Stands in for genType while parsing: the parser only knows real GLSL types. It must be a
// real type name that library code never uses in generic functions by accident, so the
// generic positions are recovered from the source text instead (see genericParams).
const GENTYPE = /\bgenType\b/g;

/** Parses GLSL text that should hold only function definitions, returning their signatures. */
export function parseFunctions(source: string): ParseFunctionsResult {
  let program: Program;
  try {
    program = parser.parse(source.replace(GENTYPE, 'vec4   '), { quiet: true, includeLocation: true });
  } catch (e) {
    return { ok: false, error: syntaxProblem(e) };
  }
  const functions: Signature[] = [];
  for (const node of program.program) {
    if (node.type === 'function') functions.push(signatureOf(node, source));
  }
  return { ok: true, program, functions };
}

function syntaxProblem(e: unknown): GlslSyntaxProblem {
  const err = e as { message?: string; location?: { start?: { line?: number; column?: number } } };
  return {
    message: String(err.message ?? e),
    line: err.location?.start?.line ?? 1,
    column: err.location?.start?.column ?? 1,
  };
}

function signatureOf(fn: FunctionNode, source: string): Signature {
  const header = fn.prototype.header;
  const name = header.name.identifier;
  const line = fn.location?.start.line ?? 1;
  const generic = genericParams(source, name);
  const params = (fn.prototype.parameters ?? [])
    .map((p, i) => paramOf(p, generic?.[i] ?? false))
    .filter((p): p is SignatureParam => p !== null);
  const returnGeneric = generic?.returnGeneric ?? false;
  return { name, returnType: returnGeneric ? 'genType' : typeName(header.returnType.specifier), params, line };
}

function paramOf(p: ParameterDeclarationNode, generic: boolean): SignatureParam | null {
  const type = generic ? 'genType' : typeName(p.specifier);
  if (type === 'void') return null; // f(void)
  const qualifiers = (p.qualifier ?? []).map((q) => tokenOf(q));
  const qualifier: ParamQualifier = qualifiers.includes('inout') ? 'inout' : qualifiers.includes('out') ? 'out' : 'in';
  const name = p.identifier?.identifier ?? '';
  const quantifier = (p.quantifier ?? p.specifier.quantifier) as AstNode[] | null;
  const arraySize = quantifier?.length ? arrayLength(quantifier[0]) : undefined;
  return arraySize === undefined ? { name, type, qualifier } : { name, type, qualifier, arraySize };
}

function arrayLength(spec: AstNode): number | undefined {
  const expr = (spec as { expression?: { type?: string; token?: string } }).expression;
  return expr?.type === 'int_constant' && expr.token !== undefined ? Number.parseInt(expr.token, 10) : undefined;
}

function typeName(specifier: AstNode): string {
  const inner = (specifier as { specifier?: AstNode }).specifier ?? specifier;
  return tokenOf(inner);
}

function tokenOf(node: AstNode): string {
  const n = node as { token?: string; identifier?: string };
  return n.token ?? n.identifier ?? '';
}

/**
 * Which parameters of function `name` are written `genType` in the original text (the
 * parsed AST only sees the stand-in type). Returns null when the header is not found.
 */
function genericParams(source: string, name: string): (boolean[] & { returnGeneric: boolean }) | null {
  const header = new RegExp(`(\\w+)\\s+${name}\\s*\\(([^)]*)\\)`).exec(source);
  if (!header) return null;
  const flags = header[2]
    .split(',')
    .map((p) => p.trim())
    .filter((p) => p !== '' && p !== 'void')
    .map((p) => /\bgenType\b/.test(p)) as boolean[] & { returnGeneric: boolean };
  flags.returnGeneric = header[1] === 'genType';
  return flags;
}
