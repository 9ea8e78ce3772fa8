/**
 * Loops in code nodes must end, and soon: a graph shared as a link or a file runs its code
 * nodes on the viewer's GPU, and a loop that never ends (or runs a billion times per
 * pixel) hangs it. So a code node may only use `for` loops of the counted form
 *
 *   for (int i = A; i < B; i++)      (<, <=, >, >=; i++, i--, ++i, --i, i += S, i -= S)
 *
 * where A, B and S are integer literals, `const int` locals initialised with one, or
 * `a.length()` of an array of literal size, with a counter that moves towards B and that
 * the body does not write; `while` and `do ... while` are refused. The iterations multiply through nested
 * loops and through calls to the code's own functions, and that product may not exceed
 * MAX_LOOP_ITERATIONS. A function calling itself (recursion, which GLSL ES forbids) is
 * refused too, unless an overload of the same name is defined before it (the call may be
 * to that one; GLSL compilers reject real recursion when linking).
 */
import type { Signature } from '../nodes/signature';
import type { CodeProblem } from './codeProblem';
import type { CodeProgram, Expr, FunctionDef, Stmt } from './codeSyntax';

/** The most loop iterations one call of a code node's function may run (nested loops and calls multiply). */
export const MAX_LOOP_ITERATIONS = 1024;

const FORM =
  "write it as for (int i = A; i < B; i++) where A and B are whole-number literals, const int locals or an array's .length() (or <=, >, >=, i--, i += S, i -= S)";

type Node = Stmt | Expr;
type ForLoop = Stmt & { readonly kind: 'for' };

/** The problems of the loops and calls in `program`'s functions (`signatures` in the same order). */
export function loopProblems(program: CodeProgram, signatures: readonly Signature[]): CodeProblem[] {
  const problems: CodeProblem[] = [];
  const cost = new Map<string, number>();
  const outParams = new Map<string, Set<number>>();
  const functions = program.statements.filter((s): s is FunctionDef => s.kind === 'function');
  functions.forEach((fn, k) => {
    const name = fn.name;
    const earlierOverload = cost.has(name);
    const own = functionCost(fn, name, earlierOverload, cost, outParams, problems);
    cost.set(name, Math.max(cost.get(name) ?? 1, own));
    const outs = outParams.get(name) ?? new Set<number>();
    signatures[k]?.params.forEach((p, i) => p.qualifier !== 'in' && outs.add(i));
    outParams.set(name, outs);
  });
  return problems;
}

/** Walks one function: checks its loops and calls, returns its largest iteration product. */
function functionCost(
  fn: FunctionDef,
  name: string,
  earlierOverload: boolean,
  cost: ReadonlyMap<string, number>,
  outParams: ReadonlyMap<string, ReadonlySet<number>>,
  problems: CodeProblem[],
): number {
  let worst = 1;
  const reported = new Set<Node>();
  const tooMany = (node: Node, product: number) => {
    worst = Math.max(worst, product);
    if (product > MAX_LOOP_ITERATIONS && !reported.has(node)) {
      reported.add(node);
      problems.push({
        code: 'code-forbidden',
        line: node.at.line,
        message: `this runs up to ${product} loop iterations per call, more than the ${MAX_LOOP_ITERATIONS} a code node may (nested loops and calls multiply): lower the loop bounds`,
      });
    }
  };
  // The constants are looked up only in functions with a for loop.
  let known: ((node: Expr | undefined) => number | null) | undefined;
  const resolve = (node: Expr | undefined) => (known ??= constants(fn))(node);
  // Iterative: the nesting of untrusted code is not bounded by anything but its length.
  const work: { node: Node; factor: number }[] = [{ node: fn.body, factor: 1 }];
  while (work.length) {
    const { node, factor } = work.pop()!;
    let childFactor = factor;
    if (node.kind === 'while' || node.kind === 'do') {
      problems.push({
        code: 'code-forbidden',
        line: node.at.line,
        message: `a ${node.kind === 'while' ? 'while' : 'do-while'} loop is not allowed in a code node: its end cannot be checked, and a loop that never ends hangs the GPU of whoever opens the graph; ${FORM}`,
      });
    } else if (node.kind === 'for') {
      const loop = countedLoop(node, outParams, resolve);
      if (typeof loop === 'string')
        problems.push({
          code: 'code-forbidden',
          line: node.at.line,
          message: `this for loop cannot be shown to end: ${loop}; ${FORM}`,
        });
      else {
        childFactor = factor * Math.max(1, loop);
        tooMany(node, childFactor);
      }
    } else if (node.kind === 'call') {
      const callee = node.callee;
      if (callee === name && !earlierOverload)
        problems.push({
          code: 'code-forbidden',
          line: node.at.line,
          message: `${name}() calls itself: recursion is not allowed in GLSL ES; use a bounded for loop instead`,
        });
      else if (cost.has(callee)) tooMany(node, factor * (cost.get(callee) as number));
    }
    for (const child of children(node)) work.push({ node: child, factor: childFactor });
  }
  return worst;
}

/** The iteration count of a counted for loop, or why it is not one. */
function countedLoop(
  loop: ForLoop,
  outParams: ReadonlyMap<string, ReadonlySet<number>>,
  resolve: (node: Expr | undefined) => number | null,
): number | string {
  const init = loop.init;
  if (init?.kind !== 'decl' || init.vars.length !== 1) return 'it does not declare its counter (int i = A)';
  if (init.type.name !== 'int' || init.type.array !== undefined || init.vars[0].array !== undefined)
    return 'its counter is not an int';
  const counter = init.vars[0].name;
  const start = resolve(init.vars[0].init);
  if (start === null) return `${counter} does not start at a constant whole number`;
  const cond = loop.cond;
  const op = cond?.kind === 'binary' ? cond.op : undefined;
  if (cond?.kind !== 'binary' || !op || !['<', '<=', '>', '>='].includes(op) || identifierName(cond.left) !== counter)
    return `its condition is not ${counter} < B, <= B, > B or >= B`;
  const end = resolve(cond.right);
  if (end === null) return `its bound is not a constant whole number`;
  const step = stepOf(loop.step, counter, resolve);
  if (step === null)
    return `its step is not ${counter}++, ${counter}--, ${counter} += S or ${counter} -= S with a literal S > 0`;
  if (step > 0 !== (op === '<' || op === '<=')) return `${counter} moves away from its bound`;
  const written = writes(loop.body, counter, outParams);
  if (written) return `the body changes ${counter} (line ${written})`;
  const span = step > 0 ? end - start : start - end;
  const size = Math.abs(step);
  return op === '<' || op === '>' ? Math.max(0, Math.ceil(span / size)) : Math.max(0, Math.floor(span / size) + 1);
}

/** +S, -S for the counter's step, or null. */
function stepOf(op: Expr | null, counter: string, resolve: (node: Expr | undefined) => number | null): number | null {
  if ((op?.kind === 'postfix' || op?.kind === 'unary') && identifierName(op.operand) === counter)
    return op.op === '++' ? 1 : op.op === '--' ? -1 : null;
  if (op?.kind === 'assign' && identifierName(op.left) === counter) {
    const s = resolve(op.right);
    if (s === null || s <= 0) return null;
    return op.op === '+=' ? s : op.op === '-=' ? -s : null;
  }
  return null;
}

/** The line where `body` writes `counter` (assignment, ++/--, or an out argument of the code's own functions), or 0. */
function writes(body: Stmt, counter: string, outParams: ReadonlyMap<string, ReadonlySet<number>>): number {
  const work: Node[] = [body];
  while (work.length) {
    const n = work.pop()!;
    if (n.kind === 'assign' && identifierName(n.left) === counter) return n.at.line;
    if (
      (n.kind === 'postfix' || n.kind === 'unary') &&
      identifierName(n.operand) === counter &&
      (n.op === '++' || n.op === '--')
    )
      return n.at.line;
    if (n.kind === 'call') {
      const outs = outParams.get(n.callee);
      if (outs && n.args.some((a, i) => outs.has(i) && identifierName(a) === counter)) return n.at.line;
    }
    work.push(...children(n));
  }
  return 0;
}

/**
 * The constant value of a loop bound in `fn`: an integer literal, a `const int` local
 * initialised with one, or `a.length()` of an array declared with a literal size. A name
 * counts only when every declaration of it in the function is such a constant (the
 * largest one is taken), so a shadowing variable cannot slip in.
 */
function constants(fn: FunctionDef): (node: Expr | undefined) => number | null {
  const values = new Map<string, (number | null)[]>();
  const lengths = new Map<string, (number | null)[]>();
  const add = (map: Map<string, (number | null)[]>, name: string, v: number | null) => {
    const list = map.get(name);
    if (list) list.push(v);
    else map.set(name, [v]);
  };
  const sizeOf = (size: Expr | null | undefined) => (size ? intLiteral(size) : null);
  for (const p of fn.params) {
    if (!p.name) continue;
    add(values, p.name, null);
    add(lengths, p.name, sizeOf(p.array) ?? sizeOf(p.type.array));
  }
  const work: Node[] = [fn.body];
  while (work.length) {
    const n = work.pop()!;
    if (n.kind === 'decl') {
      const isConstInt = n.qualifiers.includes('const') && n.type.name === 'int' && n.type.array === undefined;
      for (const d of n.vars) {
        add(values, d.name, isConstInt && d.array === undefined ? intLiteral(d.init) : null);
        add(lengths, d.name, sizeOf(d.array) ?? sizeOf(n.type.array));
      }
    }
    work.push(...children(n));
  }
  const all = (list: (number | null)[] | undefined) =>
    list && list.every((v) => v !== null) ? Math.max(...(list as number[])) : null;
  return (node) => {
    const literal = intLiteral(node);
    if (literal !== null) return literal;
    const name = identifierName(node);
    if (name !== null) return all(values.get(name));
    // a.length()
    if (node?.kind === 'method' && node.name === 'length' && node.args.length === 0) {
      const array = identifierName(node.object);
      return array === null ? null : all(lengths.get(array));
    }
    return null;
  };
}

function intLiteral(node: Expr | undefined): number | null {
  if (node?.kind === 'int') {
    const t = node.text;
    if (!/^(?:0[xX][0-9a-fA-F]+|\d+)$/.test(t)) return null;
    const v = /^0[xX]/.test(t)
      ? Number.parseInt(t.slice(2), 16)
      : /^0[0-7]+$/.test(t)
        ? Number.parseInt(t, 8)
        : Number(t);
    return Number.isSafeInteger(v) ? v : null;
  }
  if (node?.kind === 'unary' && (node.op === '-' || node.op === '+')) {
    const v = intLiteral(node.operand);
    return v === null ? null : node.op === '-' ? -v : v;
  }
  if (node?.kind === 'group') return intLiteral(node.expr);
  return null;
}

function identifierName(node: Expr | null | undefined): string | null {
  return node?.kind === 'name' ? node.name : null;
}

/** The syntax nodes directly below `node`. */
function children(node: Node): readonly Node[] {
  switch (node.kind) {
    case 'block':
      return node.body;
    case 'decl': {
      const out: Node[] = node.type.array ? [node.type.array] : [];
      for (const v of node.vars) {
        if (v.array) out.push(v.array);
        if (v.init) out.push(v.init);
      }
      return out;
    }
    case 'expr':
      return [node.expr];
    case 'if':
      return node.otherwise ? [node.cond, node.then, node.otherwise] : [node.cond, node.then];
    case 'for':
      return [node.init, node.cond, node.step, node.body].filter((n): n is Node => n !== null);
    case 'while':
      return [node.cond, node.body];
    case 'do':
      return [node.body, node.cond];
    case 'switch':
      return [node.subject, ...node.body];
    case 'case':
      return node.value ? [node.value] : [];
    case 'jump':
      return node.value ? [node.value] : [];
    case 'call':
    case 'construct':
      return node.args;
    case 'method':
      return [node.object, ...node.args];
    case 'member':
      return [node.object];
    case 'index':
      return [node.object, node.index];
    case 'unary':
    case 'postfix':
      return [node.operand];
    case 'binary':
    case 'assign':
      return [node.left, node.right];
    case 'ternary':
      return [node.cond, node.then, node.otherwise];
    case 'sequence':
      return node.items;
    case 'group':
      return [node.expr];
    default:
      return [];
  }
}
