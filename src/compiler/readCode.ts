/**
 * Reads a code node's GLSL into the tree of codeSyntax.ts: a recursive-descent reader of
 * GLSL ES 3.00 function definitions, their statements and expressions, linear in the text
 * (@shaderfrog/glsl-parser's PEG parser took 1.5 s and 400 MB for 1,000 lines and grew
 * faster than the text; README "Code nodes at size"). It accepts what GLSL accepts inside
 * functions and reads top-level declarations only far enough to say what they are (a code
 * node refuses them). Syntax errors say what a shader programmer would, at the place to
 * fix: `missing ";" at the end of line 12`. Nesting is bounded (MAX_NESTING), so hostile
 * text cannot overflow the stack.
 */
import type {
  At,
  CodeProgram,
  Declarator,
  Expr,
  FunctionDef,
  GlobalDecl,
  Param,
  Stmt,
  StructDecl,
  TypeRef,
} from './codeSyntax';
import { GlslSyntaxError, tokenize, type Token } from './glslTokens';

export { GlslSyntaxError };

/** How deep blocks, parentheses and operators may nest in a code node. */
export const MAX_NESTING = 256;

/** GLSL ES 3.00 type keywords, and genType (texgraph's generic placeholder). */
export const TYPE_KEYWORDS: ReadonlySet<string> = new Set([
  'void',
  'bool',
  'int',
  'uint',
  'float',
  'genType',
  ...['vec', 'bvec', 'ivec', 'uvec'].flatMap((v) => [2, 3, 4].map((n) => `${v}${n}`)),
  'mat2',
  'mat3',
  'mat4',
  ...[2, 3, 4].flatMap((a) => [2, 3, 4].map((b) => `mat${a}x${b}`)),
  ...['', 'i', 'u'].flatMap((p) => ['2D', '3D', 'Cube', '2DArray'].map((s) => `${p}sampler${s}`)),
  'sampler2DShadow',
  'samplerCubeShadow',
  'sampler2DArrayShadow',
]);

const QUALIFIERS = new Set([
  'const',
  'in',
  'out',
  'inout',
  'uniform',
  'centroid',
  'flat',
  'smooth',
  'invariant',
  'highp',
  'mediump',
  'lowp',
  'attribute',
  'varying',
  'layout',
]);
const STATEMENT_WORDS = new Set([
  'if',
  'else',
  'for',
  'while',
  'do',
  'switch',
  'case',
  'default',
  'break',
  'continue',
  'return',
  'discard',
  'struct',
  'precision',
  'true',
  'false',
]);
const ASSIGN = new Set(['=', '+=', '-=', '*=', '/=', '%=', '<<=', '>>=', '&=', '^=', '|=']);
// Binary operators by precedence, loosest first (GLSL ES 3.00 section 5.1).
const BINARY: readonly (readonly string[])[] = [
  ['||'],
  ['^^'],
  ['&&'],
  ['|'],
  ['^'],
  ['&'],
  ['==', '!='],
  ['<', '>', '<=', '>='],
  ['<<', '>>'],
  ['+', '-'],
  ['*', '/', '%'],
];
const PRECEDENCE = new Map<string, number>(BINARY.flatMap((ops, level) => ops.map((op) => [op, level] as const)));

/** Reads `text`; throws GlslSyntaxError at the first mistake. */
export function readCode(text: string): CodeProgram {
  return new Reader(tokenize(text)).program();
}

/** A word that cannot be a variable or function name. */
export function isReserved(word: string): boolean {
  return TYPE_KEYWORDS.has(word) || QUALIFIERS.has(word) || STATEMENT_WORDS.has(word);
}

function shown(t: Token): string {
  return t.kind === 'end' ? 'the end of the code' : `"${t.text}"`;
}

class Reader {
  private i = 0;
  private depth = 0;
  /** Struct names declared so far: `S(...)` constructs, `S s;` declares. */
  private readonly structs = new Set<string>();
  /** Open braces of the function being read, innermost last. */
  private readonly braces: Token[] = [];

  constructor(private readonly tokens: readonly Token[]) {}

  private peek(k = 0): Token {
    return this.tokens[Math.min(this.i + k, this.tokens.length - 1)];
  }

  private next(): Token {
    const t = this.tokens[this.i];
    if (t.kind !== 'end') this.i++;
    return t;
  }

  private isOp(text: string, k = 0): boolean {
    const t = this.peek(k);
    return t.kind === 'op' && t.text === text;
  }

  private isWord(text: string, k = 0): boolean {
    const t = this.peek(k);
    return t.kind === 'word' && t.text === text;
  }

  private at(t: Token): At {
    return { line: t.line, offset: t.start };
  }

  private fail(message: string, t: Token = this.peek()): never {
    throw new GlslSyntaxError(message, t.line, t.column);
  }

  /** Consumes `text`, or fails saying it is missing: at the end of the previous line when the next token is on a later one. */
  private expect(text: string, context: string, open?: Token): Token {
    const t = this.peek();
    if (t.kind === 'op' && t.text === text) return this.next();
    const prev = this.tokens[this.i - 1];
    if (text === ';' && prev && (t.kind === 'end' || t.line > prev.line)) {
      throw new GlslSyntaxError(
        `missing ";" at the end of line ${prev.line}`,
        prev.line,
        prev.column + prev.text.length,
      );
    }
    if (open)
      this.fail(
        `missing "${text}" to close the "${open.text}" at line ${open.line}, column ${open.column}: found ${shown(t)} ${context}`,
        t,
      );
    if (prev && t.kind !== 'end' && t.line > prev.line) {
      throw new GlslSyntaxError(
        `missing "${text}" ${context}, at the end of line ${prev.line}`,
        prev.line,
        prev.column + prev.text.length,
      );
    }
    this.fail(`expected "${text}" ${context} but found ${shown(t)}`, t);
  }

  private name(what: string): Token {
    const t = this.peek();
    if (t.kind !== 'word') this.fail(`expected ${what} but found ${shown(t)}`, t);
    if (isReserved(t.text)) this.fail(`"${t.text}" is a GLSL keyword and cannot be used as ${what}`, t);
    return this.next();
  }

  private enter(t: Token): void {
    if (++this.depth > MAX_NESTING)
      this.fail(
        `the code nests deeper than ${MAX_NESTING} levels (blocks, parentheses and operators) here; split it into functions`,
        t,
      );
  }

  private leave(): void {
    this.depth--;
  }

  program(): CodeProgram {
    const statements: (FunctionDef | GlobalDecl)[] = [];
    while (this.peek().kind !== 'end') statements.push(this.topLevel());
    return { statements };
  }

  private topLevel(): FunctionDef | GlobalDecl {
    const first = this.peek();
    if (first.kind === 'op') {
      if (first.text === ';') {
        this.next();
        return { kind: 'global', what: 'a stray ";"', at: this.at(first) };
      }
      if (first.text === '}') this.fail('unexpected "}": there is no "{" for it to close', first);
      this.fail(
        `unexpected ${shown(first)}: a code node holds function definitions, such as float f(vec3 p) { ... }`,
        first,
      );
    }
    if (first.kind !== 'word')
      this.fail(
        `unexpected ${shown(first)}: a code node holds function definitions, such as float f(vec3 p) { ... }`,
        first,
      );
    if (first.text === 'precision') {
      this.skipTo(';');
      return { kind: 'global', what: 'a precision statement', at: this.at(first) };
    }
    const qualifiers = this.qualifiers();
    const t = this.peek();
    if (
      qualifiers.length &&
      t.kind === 'word' &&
      !TYPE_KEYWORDS.has(t.text) &&
      !this.structs.has(t.text) &&
      t.text !== 'struct' &&
      this.isOp('{', 1)
    ) {
      this.skipTo(';');
      return { kind: 'global', what: 'an interface block', at: this.at(first) };
    }
    if (qualifiers.length && t.kind === 'word' && (this.isOp(';', 1) || this.isOp(',', 1))) {
      this.skipTo(';');
      return { kind: 'global', what: 'a global qualifier declaration', at: this.at(first) };
    }
    const type = this.type();
    if (type.struct && this.isOp(';')) {
      this.next();
      return { kind: 'global', what: 'a struct declaration', at: this.at(first) };
    }
    const nameTok = this.name('a function or variable name');
    if (this.isOp('(') && !type.struct) return this.functionRest(first, type, nameTok, qualifiers);
    this.declarators(nameTok);
    this.expect(';', 'after the declaration');
    const what = type.struct
      ? 'a struct declaration'
      : qualifiers.includes('uniform')
        ? 'a uniform declaration'
        : qualifiers.some((q) => q === 'in' || q === 'out' || q === 'attribute' || q === 'varying')
          ? 'a shader input/output declaration'
          : 'a global variable';
    return { kind: 'global', what, at: this.at(first) };
  }

  /** Skips to just past the next `what` outside braces, parentheses and brackets. */
  private skipTo(what: string): void {
    const open: Token[] = [];
    for (;;) {
      const t = this.next();
      if (t.kind === 'end') {
        if (open.length)
          this.fail(
            `missing "${{ '{': '}', '(': ')', '[': ']' }[open[open.length - 1].text]}" to close the "${open[open.length - 1].text}" at line ${open[open.length - 1].line}`,
            t,
          );
        this.fail(
          `missing "${what}" at the end of line ${this.tokens[this.i - 1]?.line ?? t.line}`,
          this.tokens[this.i - 1] ?? t,
        );
      }
      if (t.kind !== 'op') continue;
      if (t.text === '{' || t.text === '(' || t.text === '[') open.push(t);
      else if (t.text === '}' || t.text === ')' || t.text === ']') open.pop();
      else if (t.text === what && open.length === 0) return;
    }
  }

  private functionRest(
    first: Token,
    returnType: TypeRef,
    nameTok: Token,
    qualifiers: readonly string[],
  ): FunctionDef | GlobalDecl {
    const open = this.next(); // (
    const params: Param[] = [];
    if (this.isWord('void') && this.isOp(')', 1)) this.next();
    else if (!this.isOp(')')) {
      for (;;) {
        params.push(this.param());
        if (this.isOp(',')) {
          this.next();
          continue;
        }
        break;
      }
    }
    this.expect(')', 'after the parameters', open);
    if (this.isOp(';')) {
      this.next();
      return { kind: 'global', what: 'a function prototype', at: this.at(first) };
    }
    if (qualifiers.length) this.fail(`a function cannot be declared ${qualifiers.join(' ')}`, first);
    if (!this.isOp('{')) {
      const prev = this.tokens[this.i - 1];
      if (this.peek().line > prev.line || this.peek().kind === 'end')
        throw new GlslSyntaxError(
          `missing "{" after ${nameTok.text}(...) at the end of line ${prev.line}: a function's body is in braces`,
          prev.line,
          prev.column + 1,
        );
      this.fail(`expected "{" to start the body of ${nameTok.text}() but found ${shown(this.peek())}`);
    }
    const body = this.block();
    return {
      kind: 'function',
      name: nameTok.text,
      nameAt: this.at(nameTok),
      returnType,
      params,
      body,
      at: this.at(first),
      end: this.tokens[this.i - 1].end,
    };
  }

  private param(): Param {
    const first = this.peek();
    const qualifiers = this.qualifiers();
    const type = this.type();
    let name = '';
    let array: Expr | null | undefined;
    if (this.peek().kind === 'word') {
      name = this.name('a parameter name').text;
      if (this.isOp('[')) array = this.arraySize();
    }
    return { name, type, qualifiers, ...(array !== undefined ? { array } : {}), at: this.at(first) };
  }

  private qualifiers(): string[] {
    const out: string[] = [];
    while (this.peek().kind === 'word' && QUALIFIERS.has(this.peek().text)) {
      const q = this.next();
      if (q.text === 'layout' && this.isOp('(')) this.skipParens();
      out.push(q.text);
    }
    return out;
  }

  private skipParens(): void {
    const open = this.next();
    let depth = 1;
    while (depth > 0) {
      const t = this.next();
      if (t.kind === 'end') this.fail(`missing ")" to close the "(" at line ${open.line}, column ${open.column}`, t);
      if (t.kind === 'op' && t.text === '(') depth++;
      if (t.kind === 'op' && t.text === ')') depth--;
    }
  }

  /** A type: a keyword, a struct name or an in-place struct declaration, with an optional array size. */
  private type(): TypeRef {
    const t = this.peek();
    if (t.kind !== 'word') this.fail(`expected a type (float, vec3, ...) but found ${shown(t)}`, t);
    let struct: StructDecl | undefined;
    let name: string;
    if (t.text === 'struct') {
      struct = this.struct();
      name = struct.name;
    } else {
      if (isReserved(t.text) && !TYPE_KEYWORDS.has(t.text))
        this.fail(`expected a type (float, vec3, ...) but found "${t.text}"`, t);
      this.next();
      name = t.text;
    }
    const array = this.isOp('[') ? this.arraySize() : undefined;
    return {
      name,
      builtin: TYPE_KEYWORDS.has(name),
      ...(array !== undefined ? { array } : {}),
      ...(struct ? { struct } : {}),
      at: this.at(t),
    };
  }

  private struct(): StructDecl {
    const kw = this.next();
    const name = this.peek().kind === 'word' ? this.name('a struct name').text : '';
    const open = this.expect('{', "to start the struct's fields");
    const fields: { type: TypeRef; names: string[] }[] = [];
    while (!this.isOp('}')) {
      if (this.peek().kind === 'end')
        this.fail(`missing "}" to close the struct's "{" at line ${open.line}`, this.peek());
      this.qualifiers();
      const type = this.type();
      const names: string[] = [];
      for (;;) {
        names.push(this.name('a field name').text);
        if (this.isOp('[')) this.arraySize();
        if (!this.isOp(',')) break;
        this.next();
      }
      this.expect(';', 'after the field');
      fields.push({ type, names });
    }
    this.next();
    if (name) this.structs.add(name);
    return { name, fields, at: this.at(kw) };
  }

  private arraySize(): Expr | null {
    const open = this.next(); // [
    if (this.isOp(']')) {
      this.next();
      return null;
    }
    const size = this.expression();
    this.expect(']', 'after the array size', open);
    return size;
  }

  private declarators(first: Token): Declarator[] {
    const vars: Declarator[] = [];
    let nameTok = first;
    for (;;) {
      const array = this.isOp('[') ? this.arraySize() : undefined;
      let init: Expr | undefined;
      if (this.isOp('=')) {
        this.next();
        init = this.assignment();
      }
      vars.push({
        name: nameTok.text,
        at: this.at(nameTok),
        ...(array !== undefined ? { array } : {}),
        ...(init ? { init } : {}),
      });
      if (!this.isOp(',')) return vars;
      this.next();
      nameTok = this.name('a variable name');
    }
  }

  private block(): Stmt & { kind: 'block' } {
    const open = this.next(); // {
    this.enter(open);
    this.braces.push(open);
    const body: Stmt[] = [];
    while (!this.isOp('}')) {
      const t = this.peek();
      if (t.kind === 'end' || this.looksLikeFunction()) {
        const prev = this.tokens[this.i - 1];
        const unclosed = this.braces[this.braces.length - 1];
        throw new GlslSyntaxError(
          `missing "}" at the end of line ${prev.line}: the "{" at line ${unclosed.line} is never closed`,
          prev.line,
          prev.column + prev.text.length,
        );
      }
      body.push(this.statement());
    }
    this.next();
    this.braces.pop();
    this.leave();
    return { kind: 'block', body, at: this.at(open) };
  }

  /** A function definition starting at the first column, met inside a body: the body before it lacks a "}". */
  private looksLikeFunction(): boolean {
    const t = this.peek();
    if (t.kind !== 'word' || t.column !== 1 || !(TYPE_KEYWORDS.has(t.text) || this.structs.has(t.text))) return false;
    let k = 1;
    if (this.isOp('[', k)) return false;
    if (this.peek(k).kind !== 'word' || !this.isOp('(', k + 1)) return false;
    // Scan to the matching ")" and look for "{".
    let depth = 0;
    for (k = k + 1; ; k++) {
      const u = this.peek(k);
      if (u.kind === 'end') return false;
      if (u.kind !== 'op') continue;
      if (u.text === '(') depth++;
      else if (u.text === ')' && --depth === 0) return this.isOp('{', k + 1);
      else if (u.text === ';' || u.text === '{' || u.text === '}') return false;
    }
  }

  private statement(): Stmt {
    const t = this.peek();
    if (t.kind === 'op') {
      if (t.text === '{') return this.block();
      if (t.text === ';') {
        this.next();
        return { kind: 'empty', at: this.at(t) };
      }
    } else if (t.kind === 'word') {
      switch (t.text) {
        case 'if':
          return this.ifStatement();
        case 'for':
          return this.forStatement();
        case 'while':
          return this.whileStatement();
        case 'do':
          return this.doStatement();
        case 'switch':
          return this.switchStatement();
        case 'case':
        case 'default':
          this.fail(`"${t.text}" outside a switch`, t);
          break;
        case 'return': {
          this.next();
          const value = this.isOp(';') ? undefined : this.expression();
          this.expect(';', 'after return');
          return { kind: 'jump', word: 'return', ...(value ? { value } : {}), at: this.at(t) };
        }
        case 'break':
        case 'continue':
        case 'discard':
          this.next();
          this.expect(';', `after ${t.text}`);
          return { kind: 'jump', word: t.text, at: this.at(t) };
        case 'else':
          this.fail('"else" without an "if" before it', t);
          break;
        case 'precision':
          this.skipTo(';');
          return { kind: 'precision', at: this.at(t) };
      }
      if (this.startsDeclaration()) {
        const decl = this.declaration();
        this.expect(';', 'after the declaration');
        return decl;
      }
    }
    const expr = this.expression();
    this.expect(';', 'after the statement');
    return { kind: 'expr', expr, at: this.at(t) };
  }

  /** Whether the statement at the cursor declares variables (rather than being an expression). */
  private startsDeclaration(): boolean {
    const t = this.peek();
    if (t.kind !== 'word') return false;
    if (QUALIFIERS.has(t.text) || t.text === 'struct') return true;
    const isType = TYPE_KEYWORDS.has(t.text) || this.structs.has(t.text);
    if (isType) {
      // vec3(...) and float[3](...) are constructor expressions.
      if (this.isOp('(', 1)) return false;
      if (this.isOp('[', 1)) return !this.isOp('(', this.afterBrackets(1));
      return true;
    }
    // An unknown word followed by a name: a declaration of an unknown (misspelt) type.
    return !isReserved(t.text) && this.peek(1).kind === 'word' && !isReserved(this.peek(1).text);
  }

  /** The index (relative to the cursor) just past the brackets that open at `k`. */
  private afterBrackets(k: number): number {
    let depth = 0;
    for (; ; k++) {
      const u = this.peek(k);
      if (u.kind === 'end') return k;
      if (u.kind === 'op' && u.text === '[') depth++;
      if (u.kind === 'op' && u.text === ']' && --depth === 0) return k + 1;
    }
  }

  private declaration(): Stmt & { kind: 'decl' } {
    const first = this.peek();
    const qualifiers = this.qualifiers();
    const type = this.type();
    if (type.struct && this.isOp(';')) return { kind: 'decl', qualifiers, type, vars: [], at: this.at(first) };
    const vars = this.declarators(this.name('a variable name'));
    return { kind: 'decl', qualifiers, type, vars, at: this.at(first) };
  }

  private condition(word: string): Expr {
    const open = this.expect('(', `after ${word}`);
    this.enter(open);
    const cond = this.expression();
    this.expect(')', `after the condition of ${word}`, open);
    this.leave();
    return cond;
  }

  private nested(): Stmt {
    const t = this.peek();
    this.enter(t);
    const s = this.statement();
    this.leave();
    return s;
  }

  private ifStatement(): Stmt {
    const t = this.next();
    const cond = this.condition('if');
    const then = this.nested();
    if (this.isWord('else')) {
      this.next();
      return { kind: 'if', cond, then, otherwise: this.nested(), at: this.at(t) };
    }
    return { kind: 'if', cond, then, at: this.at(t) };
  }

  private forStatement(): Stmt {
    const t = this.next();
    const open = this.expect('(', 'after for');
    let init: Stmt | null = null;
    if (this.isOp(';')) this.next();
    else {
      init = this.startsDeclaration()
        ? this.declaration()
        : { kind: 'expr', expr: this.expression(), at: this.at(this.peek()) };
      this.expect(';', "after the for loop's start");
    }
    const cond = this.isOp(';') ? null : this.expression();
    this.expect(';', "after the for loop's condition");
    const step = this.isOp(')') ? null : this.expression();
    this.expect(')', "after the for loop's step", open);
    return { kind: 'for', init, cond, step, body: this.nested(), at: this.at(t) };
  }

  private whileStatement(): Stmt {
    const t = this.next();
    const cond = this.condition('while');
    return { kind: 'while', cond, body: this.nested(), at: this.at(t) };
  }

  private doStatement(): Stmt {
    const t = this.next();
    const body = this.nested();
    if (!this.isWord('while')) this.fail(`expected "while" after the body of do but found ${shown(this.peek())}`);
    this.next();
    const cond = this.condition('while');
    this.expect(';', 'after do ... while (...)');
    return { kind: 'do', body, cond, at: this.at(t) };
  }

  private switchStatement(): Stmt {
    const t = this.next();
    const subject = this.condition('switch');
    const open = this.expect('{', "to start the switch's cases");
    this.enter(open);
    this.braces.push(open);
    const body: Stmt[] = [];
    while (!this.isOp('}')) {
      const c = this.peek();
      if (c.kind === 'end') this.fail(`missing "}" to close the switch's "{" at line ${open.line}`, c);
      if (c.kind === 'word' && (c.text === 'case' || c.text === 'default')) {
        this.next();
        const value = c.text === 'case' ? this.expression() : null;
        this.expect(':', `after ${c.text}`);
        body.push({ kind: 'case', value, at: this.at(c) });
      } else body.push(this.statement());
    }
    this.next();
    this.braces.pop();
    this.leave();
    return { kind: 'switch', subject, body, at: this.at(t) };
  }

  expression(): Expr {
    const first = this.peek();
    const e = this.assignment();
    if (!this.isOp(',')) return e;
    const items = [e];
    while (this.isOp(',')) {
      this.next();
      items.push(this.assignment());
    }
    return { kind: 'sequence', items, at: this.at(first) };
  }

  private assignment(): Expr {
    const first = this.peek();
    const left = this.conditional();
    const op = this.peek();
    if (op.kind === 'op' && ASSIGN.has(op.text)) {
      this.next();
      this.enter(op);
      const right = this.assignment();
      this.leave();
      return { kind: 'assign', op: op.text, left, right, at: this.at(first) };
    }
    return left;
  }

  private conditional(): Expr {
    const first = this.peek();
    const cond = this.binary(0);
    if (!this.isOp('?')) return cond;
    const q = this.next();
    this.enter(q);
    const then = this.expression();
    this.expect(':', 'in the ?: expression');
    const otherwise = this.assignment();
    this.leave();
    return { kind: 'ternary', cond, then, otherwise, at: this.at(first) };
  }

  /** Binary operators of precedence `level` and tighter; left-associative chains are built in a loop, not by recursion. */
  private binary(level: number): Expr {
    if (level >= BINARY.length) return this.unary();
    const first = this.peek();
    let left = this.binary(level + 1);
    for (;;) {
      const op = this.peek();
      if (op.kind !== 'op' || PRECEDENCE.get(op.text) !== level) return left;
      this.next();
      const right = this.binary(level + 1);
      left = { kind: 'binary', op: op.text, left, right, at: this.at(first) };
    }
  }

  private unary(): Expr {
    const t = this.peek();
    if (
      t.kind === 'op' &&
      (t.text === '+' || t.text === '-' || t.text === '!' || t.text === '~' || t.text === '++' || t.text === '--')
    ) {
      this.next();
      this.enter(t);
      const operand = this.unary();
      this.leave();
      return { kind: 'unary', op: t.text, operand, at: this.at(t) };
    }
    return this.postfix();
  }

  private postfix(): Expr {
    const first = this.peek();
    let e = this.primary();
    for (;;) {
      const t = this.peek();
      if (t.kind !== 'op') return e;
      if (t.text === '[') {
        this.next();
        this.enter(t);
        const index = this.expression();
        this.expect(']', 'after the index', t);
        this.leave();
        e = { kind: 'index', object: e, index, at: this.at(first) };
      } else if (t.text === '.') {
        this.next();
        const field = this.peek();
        if (field.kind !== 'word') this.fail(`expected a field or swizzle after "." but found ${shown(field)}`, field);
        this.next();
        if (this.isOp('(')) e = { kind: 'method', object: e, name: field.text, args: this.args(), at: this.at(first) };
        else e = { kind: 'member', object: e, name: field.text, at: this.at(first) };
      } else if (t.text === '++' || t.text === '--') {
        this.next();
        e = { kind: 'postfix', op: t.text, operand: e, at: this.at(first) };
      } else return e;
    }
  }

  private args(): Expr[] {
    const open = this.next(); // (
    this.enter(open);
    const args: Expr[] = [];
    if (this.isWord('void') && this.isOp(')', 1)) this.next();
    else if (!this.isOp(')')) {
      for (;;) {
        args.push(this.assignment());
        if (!this.isOp(',')) break;
        this.next();
      }
    }
    this.expect(')', 'after the arguments', open);
    this.leave();
    return args;
  }

  private primary(): Expr {
    const t = this.peek();
    if (t.kind === 'int') {
      this.next();
      return { kind: 'int', text: t.text, at: this.at(t) };
    }
    if (t.kind === 'float') {
      this.next();
      return { kind: 'float', at: this.at(t) };
    }
    if (t.kind === 'word') {
      if (t.text === 'true' || t.text === 'false') {
        this.next();
        return { kind: 'bool', at: this.at(t) };
      }
      if (TYPE_KEYWORDS.has(t.text) || this.structs.has(t.text)) {
        const type = this.type();
        if (!this.isOp('('))
          this.fail(
            `expected "(" after the type ${type.name} (a constructor such as ${type.name}(...)) but found ${shown(this.peek())}`,
          );
        return { kind: 'construct', type, args: this.args(), at: this.at(t) };
      }
      if (isReserved(t.text)) this.fail(`unexpected "${t.text}" in an expression`, t);
      this.next();
      if (this.isOp('(')) return { kind: 'call', callee: t.text, args: this.args(), at: this.at(t) };
      return { kind: 'name', name: t.text, at: this.at(t) };
    }
    if (t.kind === 'op' && t.text === '(') {
      this.next();
      this.enter(t);
      const expr = this.expression();
      this.expect(')', 'after the expression', t);
      this.leave();
      return { kind: 'group', expr, at: this.at(t) };
    }
    const prev = this.tokens[this.i - 1];
    if (prev && prev.kind === 'op' && prev.text !== ')' && prev.text !== ']') {
      if (t.kind === 'end' || t.line > prev.line)
        throw new GlslSyntaxError(
          `missing a value after "${prev.text}" at the end of line ${prev.line}`,
          prev.line,
          prev.column + prev.text.length,
        );
      this.fail(`missing a value after "${prev.text}": found ${shown(t)}`, t);
    }
    this.fail(`expected a value or expression but found ${shown(t)}`, t);
  }
}
