/**
 * The oracle for the compiler's call scan (test/editor/polishLibraryDeps.test.ts): the
 * functions a GLSL text parsed by @shaderfrog/glsl-parser calls but does not define, read from its
 * scope index (function_call nodes), never from identifier scans: a parameter or local
 * named like a library function is not a call to it.
 */
import type { AstNode, Program } from '@shaderfrog/glsl-parser/ast';

/** A call to a function the text does not define: its name and the 1-based line of its first call. */
export interface FunctionCall {
  readonly name: string;
  readonly line: number;
}

/**
 * Calls to functions `program` does not define, in order of first call. GLSL built-ins
 * are left out by the parser unless the text redefines them; method calls such as
 * `a.length()` and constructors are not function calls. Lines need `includeLocation`.
 */
export function functionCalls(program: Program): FunctionCall[] {
  const calls: { name: string; line: number; offset: number }[] = [];
  for (const [name, overloads] of Object.entries(program.scopes[0].functions)) {
    let first: AstNode | undefined;
    let defined = false;
    for (const overload of Object.values(overloads)) {
      if (overload.declaration) defined = true;
      for (const ref of overload.references) {
        // `x.length()` is recorded as a call of `x`; its identifier is a postfix expression.
        if (ref.type !== 'function_call' || ref.identifier.type === 'postfix') continue;
        if (!first || offsetOf(ref) < offsetOf(first)) first = ref;
      }
    }
    if (!defined && first) calls.push({ name, line: first.location?.start.line ?? 1, offset: offsetOf(first) });
  }
  calls.sort((a, b) => a.offset - b.offset || (a.name < b.name ? -1 : 1));
  return calls.map(({ name, line }) => ({ name, line }));
}

function offsetOf(node: AstNode): number {
  return node.location?.start.offset ?? 0;
}
