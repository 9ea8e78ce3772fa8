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
 * Names are resolved as GLSL does: a variable is visible from just after its declarator
 * (its initialiser still sees an outer one) to the end of its block; a function from its
 * definition on (and inside itself, where a call is recursion: codeLoops.ts).
 */
import { FN_BUILT_INS } from '@shaderfrog/glsl-parser/parser/grammar.js';
import { shaderSources } from '../nodes/shaderSources.generated';
import { parseFunctions, type Signature } from '../nodes/signature';
import type { CodeProblem } from './codeProblem';
import type { CodeProgram, Expr, FunctionDef, Stmt, TypeRef } from './codeSyntax';
import { interfaceRead, libraryFunctionPaths, settingPlaceholders } from './libraryFunctions';
import { closest } from './closestName';
import { TYPE_KEYWORDS } from './readCode';

/** What the names of a code node's text resolve to. */
export interface CodeNames {
  /** shaders/ paths of the library functions the code calls, sorted. */
  readonly libraryCalls: readonly string[];
  /** Names the code may not use, each at its first use. */
  readonly problems: readonly CodeProblem[];
  /** Offsets of the names of the code's own functions: definitions and calls (renamed on emission). */
  readonly ownNames: readonly { readonly name: string; readonly offset: number }[];
}

/** Prelude functions code may call: stage-aware helpers, not state (assemble.ts). */
const PRELUDE: ReadonlySet<string> = new Set(['tg_footprint', 'tg_pixel_dx', 'tg_pixel_dy']);

/** Names of the shader interface and of generated uniforms. */
const GENERATED = /^(?:tg_|u_)/;

/** Generated function names: a local or parameter so named would hide a renamed function of the same code. */
const GENERATED_FUNCTION = /^c\d+_\d+$/;

type Problem = CodeProblem & { readonly offset: number };

/** Resolves the names `program` (a code node's text as readCode read it) uses. */
export function codeNames(program: CodeProgram): CodeNames {
  return new Resolver().run(program);
}

class Resolver {
  private readonly problems: Problem[] = [];
  private readonly reported = new Set<string>();
  /** Variable and struct-type scopes, innermost last. */
  private readonly scopes: Map<string, 'var' | 'type'>[] = [];
  private readonly functions = new Set<string>();
  /** The code's own overloads by name, for argument counts. */
  private readonly overloads = new Map<string, string[][]>();
  private readonly calls: { name: string; line: number; offset: number; args: number }[] = [];
  private readonly ownNames: { name: string; offset: number }[] = [];

  run(program: CodeProgram): CodeNames {
    for (const st of program.statements) if (st.kind === 'function') this.fn(st);
    const paths = libraryFunctionPaths();
    const libraryCalls = new Set<string>();
    const seen = new Set<string>();
    this.calls.sort((a, b) => a.offset - b.offset);
    for (const call of this.calls) {
      if (seen.has(call.name)) continue;
      seen.add(call.name);
      const path = paths.get(call.name);
      if (path === undefined) {
        const guess = closest(call.name, [...this.functions, ...FN_BUILT_INS, ...paths.keys()]);
        const message = settingPlaceholders().has(call.name)
          ? `"${call.name}" is a placeholder that a library node's setting binds; a code node has no settings: call a concrete function instead (e.g. basis_perlin3 for basis_noise)`
          : `call to unknown function "${call.name}"${guess ? ` (did you mean ${guess}?)` : ''}: it is not defined in this code, a GLSL built-in or a library function; define it above its first use or fix the name`;
        this.problems.push({ code: 'code-undeclared', line: call.line, offset: Number.MAX_SAFE_INTEGER, message });
        continue;
      }
      const read = interfaceRead(path);
      if (read !== null) {
        this.problems.push({
          code: 'code-forbidden',
          line: call.line,
          offset: Number.MAX_SAFE_INTEGER,
          message: `${call.name}() reads the shader input ${read}, which a code node may not use: ${ADVICE[read] ?? ADVICE.tg_position}`,
        });
        continue;
      }
      libraryCalls.add(path);
    }
    for (const call of this.calls) {
      const path = paths.get(call.name);
      if (path === undefined || !libraryCalls.has(path)) continue;
      const signatures = librarySignatures(path, call.name);
      if (signatures.length && !signatures.some((sig) => sig.params.length === call.args)) {
        this.problems.push({
          code: 'code-arguments',
          line: call.line,
          offset: call.offset,
          message: argumentsMessage(
            call.name,
            signatures.map((sig) => sig.params.map((p) => `${p.type} ${p.name}`)),
            call.args,
          ),
        });
      }
    }
    this.problems.sort((a, b) => a.line - b.line || a.offset - b.offset);
    return {
      libraryCalls: [...libraryCalls].sort(),
      problems: this.problems.map(({ code, line, message }) => ({ code, line, message })),
      ownNames: this.ownNames,
    };
  }

  private add(code: CodeProblem['code'], key: string, line: number, offset: number, message: string): void {
    if (this.reported.has(key)) return;
    this.reported.add(key);
    this.problems.push({ code, line, offset, message });
  }

  private lookup(name: string): 'var' | 'type' | undefined {
    for (let s = this.scopes.length - 1; s >= 0; s--) {
      const hit = this.scopes[s].get(name);
      if (hit) return hit;
    }
    return undefined;
  }

  private visible(kind: 'var' | 'type'): string[] {
    const out: string[] = [];
    for (const scope of this.scopes) for (const [name, k] of scope) if (k === kind) out.push(name);
    return out;
  }

  private declare(name: string, kind: 'var' | 'type', line: number, offset: number): void {
    if (kind === 'var' && GENERATED_FUNCTION.test(name))
      this.add(
        'code-forbidden',
        `decl ${name}`,
        line,
        offset,
        `"${name}" is a name the compiler gives to generated functions; rename this variable`,
      );
    this.scopes[this.scopes.length - 1].set(name, kind);
  }

  private fn(fn: FunctionDef): void {
    this.type(fn.returnType);
    this.functions.add(fn.name);
    const list = this.overloads.get(fn.name) ?? [];
    list.push(fn.params.filter((p) => p.name || p.type.name !== 'void').map((p) => `${p.type.name} ${p.name}`.trim()));
    this.overloads.set(fn.name, list);
    this.ownNames.push({ name: fn.name, offset: fn.nameAt.offset });
    this.scopes.push(new Map());
    for (const p of fn.params) {
      this.type(p.type);
      if (p.array) this.expr(p.array);
      if (p.name) this.declare(p.name, 'var', p.at.line, p.at.offset);
    }
    for (const st of fn.body.body) this.stmt(st);
    this.scopes.pop();
  }

  private type(type: TypeRef): void {
    if (type.array) this.expr(type.array);
    if (type.struct) {
      for (const f of type.struct.fields) this.type(f.type);
      if (type.struct.name) this.declare(type.struct.name, 'type', type.at.line, type.at.offset);
      return;
    }
    if (type.builtin || this.lookup(type.name) === 'type' || this.reported.has(`type ${type.name}`)) return;
    const guess = closest(type.name, [...TYPE_KEYWORDS, ...this.visible('type')]);
    this.add(
      'code-undeclared',
      `type ${type.name}`,
      type.at.line,
      type.at.offset,
      `unknown type "${type.name}"${guess ? ` (did you mean ${guess}?)` : ''}: a code node can use GLSL types and structs it declares inside its functions`,
    );
  }

  /** A sub-statement of if/for/while/do: a scope of its own. */
  private scoped(st: Stmt): void {
    this.scopes.push(new Map());
    this.stmt(st);
    this.scopes.pop();
  }

  private stmt(st: Stmt): void {
    switch (st.kind) {
      case 'block':
        this.scopes.push(new Map());
        for (const s of st.body) this.stmt(s);
        this.scopes.pop();
        return;
      case 'decl':
        this.type(st.type);
        for (const v of st.vars) {
          if (v.array) this.expr(v.array);
          if (v.init) this.expr(v.init);
          this.declare(v.name, 'var', v.at.line, v.at.offset);
        }
        return;
      case 'expr':
        this.expr(st.expr);
        return;
      case 'if':
        this.expr(st.cond);
        this.scoped(st.then);
        if (st.otherwise) this.scoped(st.otherwise);
        return;
      case 'for':
        this.scopes.push(new Map());
        if (st.init) this.stmt(st.init);
        if (st.cond) this.expr(st.cond);
        if (st.step) this.expr(st.step);
        this.scoped(st.body);
        this.scopes.pop();
        return;
      case 'while':
        this.scopes.push(new Map());
        this.expr(st.cond);
        this.scoped(st.body);
        this.scopes.pop();
        return;
      case 'do':
        this.scoped(st.body);
        this.expr(st.cond);
        return;
      case 'switch':
        this.expr(st.subject);
        this.scopes.push(new Map());
        for (const s of st.body) this.stmt(s);
        this.scopes.pop();
        return;
      case 'case':
        if (st.value) this.expr(st.value);
        return;
      case 'jump':
        if (st.value) this.expr(st.value);
        return;
      default:
        return;
    }
  }

  /** Walks an expression with a work list: a chain of 10,000 `+` is 10,000 levels deep. */
  private expr(root: Expr): void {
    const work: Expr[] = [root];
    // Children are pushed last-first, so they are visited in the order they are written.
    const push = (...items: Expr[]) => {
      for (let k = items.length - 1; k >= 0; k--) work.push(items[k]);
    };
    while (work.length) {
      const e = work.pop()!;
      switch (e.kind) {
        case 'name':
          this.name(e.name, e.at.line, e.at.offset);
          break;
        case 'call':
          this.call(e.callee, e.at.line, e.at.offset, e.args.length);
          push(...e.args);
          break;
        case 'construct':
          this.type(e.type);
          push(...e.args);
          break;
        case 'method':
          push(e.object, ...e.args);
          break;
        case 'member':
          push(e.object);
          break;
        case 'index':
          push(e.object, e.index);
          break;
        case 'unary':
        case 'postfix':
          push(e.operand);
          break;
        case 'binary':
        case 'assign':
          push(e.left, e.right);
          break;
        case 'ternary':
          push(e.cond, e.then, e.otherwise);
          break;
        case 'sequence':
          push(...e.items);
          break;
        case 'group':
          push(e.expr);
          break;
        default:
          break;
      }
    }
  }

  private name(name: string, line: number, offset: number): void {
    if (this.lookup(name) === 'var' || name.startsWith('gl_')) return; // gl_: GLSL itself rejects unknown ones, at this line
    if (this.reported.has(`name ${name}`)) return;
    if (GENERATED.test(name)) {
      this.add('code-forbidden', `name ${name}`, line, offset, variableMessage(name, null));
      return;
    }
    this.add(
      'code-undeclared',
      `name ${name}`,
      line,
      offset,
      variableMessage(name, closest(name, this.visible('var'))),
    );
  }

  private call(name: string, line: number, offset: number, args: number): void {
    if (this.lookup(name) === 'var') return; // calling a variable: the GLSL compiler says so
    if (this.functions.has(name)) {
      this.ownNames.push({ name, offset });
      const overloads = this.overloads.get(name) ?? [];
      if (!overloads.some((params) => params.length === args))
        this.problems.push({ code: 'code-arguments', line, offset, message: argumentsMessage(name, overloads, args) });
      return;
    }
    if (FN_BUILT_INS.has(name) || PRELUDE.has(name)) return;
    this.calls.push({ name, line, offset, args });
  }
}

/** `f() takes 2 arguments (float a, vec3 p), this call passes 3`. */
function argumentsMessage(name: string, overloads: readonly (readonly string[])[], args: number): string {
  const counts = [...new Set(overloads.map((o) => o.length))].sort((a, b) => a - b);
  const takes = counts.map((n) => `${n} argument${n === 1 ? '' : 's'}`).join(' or ');
  const forms = overloads.map((o) => `${name}(${o.join(', ')})`).join(', ');
  return `${name}() takes ${takes}, this call passes ${args}: ${forms}`;
}

const signatures = new Map<string, readonly Signature[]>();

/** The overloads of library function `name` in shaders/`path`. */
function librarySignatures(path: string, name: string): readonly Signature[] {
  const key = `${path}|${name}`;
  let hit = signatures.get(key);
  if (!hit) {
    const parsed = parseFunctions(shaderSources[path] ?? '');
    hit = parsed.ok ? parsed.functions.filter((f) => f.name === name) : [];
    signatures.set(key, hit);
  }
  return hit;
}

/** How to get each interface value through a port instead. */
const ADVICE: Readonly<Record<string, string>> = {
  tg_position: 'add a parameter (e.g. `vec3 position`) and connect a Position node to it',
  tg_uv: 'add a parameter (e.g. `vec2 uv`) and connect a UV node to it',
  tg_normal: 'add a parameter (e.g. `vec3 normal`) and connect a Normal node to it',
  tg_time: 'add a parameter (e.g. `float time`) and connect a Time node to it',
  tg_fragColor: "return the value instead: the return value is the node's output",
};

function variableMessage(name: string, guess: string | null): string {
  if (name in ADVICE) return `${name} is part of the shader interface, which a code node may not use: ${ADVICE[name]}`;
  if (GENERATED.test(name))
    return `"${name}" is a name the compiler generates, which a code node may not use: pass the value through a parameter (a parameter is an input port)`;
  return `unknown identifier "${name}"${guess ? ` (did you mean ${guess}?)` : ''}: it is not a parameter or local variable of this code (or it is used before its declaration); declare it, or add it as a parameter to make it an input`;
}
