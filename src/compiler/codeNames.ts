/**
 * What a code node's functions may name: their own parameters, locals and functions,
 * GLSL built-ins (`gl_*` variables, built-in functions), shaders/ library functions and
 * the prelude's `tg_footprint()`, `tg_pixel_dx()` and `tg_pixel_dy()`. Nothing else: not the shader interface (tg_position,
 * tg_uv, tg_normal, tg_time, tg_fragColor), not generated uniforms or functions (u_*,
 * n<k>_*, c<k>_<i>, g<d>). A code node gets values through its parameters, which is what
 * its input ports are; reading the interface directly would hide a dependency the graph
 * cannot show (and a wire could not replace). Library functions that read the interface
 * (the input/* nodes' texture_position() and the like) are refused for the same reason.
 *
 * The names come from the parser's scope index: a binding with no declaration is a read
 * (or write) of a name the code does not declare, a function with no definition is a call.
 */
import type { AstNode, Program } from '@shaderfrog/glsl-parser/ast';
import type { CodeProblem } from './codeProblem';
import { functionCalls } from './functionCalls';
import { interfaceRead, libraryFunctionPaths, settingPlaceholders } from './libraryFunctions';

/** What the names of a code node's text resolve to. */
export interface CodeNames {
  /** shaders/ paths of the library functions the code calls, sorted. */
  readonly libraryCalls: readonly string[];
  /** Names the code may not use, each at its first line. */
  readonly problems: readonly CodeProblem[];
}

/** Prelude functions code may call: stage-aware helpers, not state (assemble.ts). */
const PRELUDE: ReadonlySet<string> = new Set(['tg_footprint', 'tg_pixel_dx', 'tg_pixel_dy']);

/** Names of the shader interface and of generated uniforms. */
const GENERATED = /^(?:tg_|u_)/;

/** Generated function names: a local or parameter so named would hide a renamed function of the same code. */
const GENERATED_FUNCTION = /^c\d+_\d+$/;

/** Resolves the names `program` (a code node's parsed text, with locations) uses. */
export function codeNames(program: Program): CodeNames {
  const problems: (CodeProblem & { readonly offset: number })[] = [];
  const add = (code: CodeProblem['code'], node: AstNode | undefined, message: string) => problems.push({ code, line: node?.location?.start.line ?? 1, offset: node?.location?.start.offset ?? 0, message });
  for (const scope of program.scopes) {
    for (const [name, entry] of Object.entries(scope.bindings)) {
      const first = earliest(entry.references);
      if (entry.declaration) {
        if (GENERATED_FUNCTION.test(name)) add('code-forbidden', entry.declaration, `"${name}" is a name the compiler gives to generated functions; rename this variable`);
        continue;
      }
      if (name.startsWith('gl_')) continue; // reserved for built-ins: GLSL itself rejects unknown ones, at this line
      add(GENERATED.test(name) ? 'code-forbidden' : 'code-undeclared', first, variableMessage(name));
    }
    for (const [name, entry] of Object.entries(scope.types)) {
      if (!entry.declaration) add('code-undeclared', earliest(entry.references), `unknown type "${name}": a code node can use GLSL types and structs it declares inside its functions`);
    }
  }
  const paths = libraryFunctionPaths();
  const libraryCalls = new Set<string>();
  for (const call of functionCalls(program)) {
    if (PRELUDE.has(call.name)) continue;
    const path = paths.get(call.name);
    if (path === undefined) {
      const message = settingPlaceholders().has(call.name)
        ? `"${call.name}" is a placeholder that a library node's setting binds; a code node has no settings: call a concrete function instead (e.g. basis_perlin3 for basis_noise)`
        : `call to unknown function "${call.name}": it is not defined in this code, a GLSL built-in or a library function; define it above its first use or fix the name`;
      problems.push({ code: 'code-undeclared', line: call.line, offset: Number.MAX_SAFE_INTEGER, message });
      continue;
    }
    const read = interfaceRead(path);
    if (read !== null) {
      problems.push({ code: 'code-forbidden', line: call.line, offset: Number.MAX_SAFE_INTEGER, message: `${call.name}() reads the shader input ${read}, which a code node may not use: ${ADVICE[read] ?? ADVICE.tg_position}` });
      continue;
    }
    libraryCalls.add(path);
  }
  problems.sort((a, b) => a.line - b.line || a.offset - b.offset);
  return { libraryCalls: [...libraryCalls].sort(), problems: problems.map(({ code, line, message }) => ({ code, line, message })) };
}

/** How to get each interface value through a port instead. */
const ADVICE: Readonly<Record<string, string>> = {
  tg_position: 'add a parameter (e.g. `vec3 position`) and connect a Position node to it',
  tg_uv: 'add a parameter (e.g. `vec2 uv`) and connect a UV node to it',
  tg_normal: 'add a parameter (e.g. `vec3 normal`) and connect a Normal node to it',
  tg_time: 'add a parameter (e.g. `float time`) and connect a Time node to it',
  tg_fragColor: 'return the value instead: the return value is the node\'s output',
};

function variableMessage(name: string): string {
  if (name in ADVICE) return `${name} is part of the shader interface, which a code node may not use: ${ADVICE[name]}`;
  if (GENERATED.test(name)) return `"${name}" is a name the compiler generates, which a code node may not use: pass the value through a parameter (a parameter is an input port)`;
  return `unknown identifier "${name}": it is not a parameter or local variable of this code (or it is used before its declaration); declare it, or add it as a parameter to make it an input`;
}

function earliest(nodes: readonly AstNode[]): AstNode | undefined {
  let first: AstNode | undefined;
  for (const n of nodes) if (!first || (n.location?.start.offset ?? 0) < (first.location?.start.offset ?? 0)) first = n;
  return first;
}
