/**
 * The syntax tree of a code node's text as readCode.ts builds it: what texgraph's
 * code-node rules read (function signatures, declarations and their scopes, calls, loops),
 * every node with the line and offset where it starts. Full type checking is the GLSL
 * compiler's (glslangValidator in Node, the driver in the browser).
 */

/** Where a node starts: 1-based line, offset in the text. */
export interface At {
  readonly line: number;
  readonly offset: number;
}

/** A type as written: a built-in type keyword (float, vec3, genType, ...) or a struct name, maybe an array. */
export interface TypeRef {
  readonly name: string;
  readonly builtin: boolean;
  /** `[N]` after the type: its size expression; null for `[]`; absent when not an array. */
  readonly array?: Expr | null;
  /** The struct declared in place (`struct S { ... } s;`). */
  readonly struct?: StructDecl;
  readonly at: At;
}

export interface StructDecl {
  readonly name: string;
  readonly fields: readonly { readonly type: TypeRef; readonly names: readonly string[] }[];
  readonly at: At;
}

export type Expr =
  | { readonly kind: 'name'; readonly name: string; readonly at: At }
  | { readonly kind: 'int'; readonly text: string; readonly at: At }
  | { readonly kind: 'float' | 'bool'; readonly at: At }
  /** A call of a function by name (the code's own, a built-in or a library function). */
  | { readonly kind: 'call'; readonly callee: string; readonly args: readonly Expr[]; readonly at: At }
  /** A constructor: vec3(...), float[3](...), S(...) of a struct S. */
  | { readonly kind: 'construct'; readonly type: TypeRef; readonly args: readonly Expr[]; readonly at: At }
  /** A method: only `a.length()` in GLSL ES 3.00. */
  | {
      readonly kind: 'method';
      readonly object: Expr;
      readonly name: string;
      readonly args: readonly Expr[];
      readonly at: At;
    }
  | { readonly kind: 'member'; readonly object: Expr; readonly name: string; readonly at: At }
  | { readonly kind: 'index'; readonly object: Expr; readonly index: Expr; readonly at: At }
  /** Prefix operators, ++ and -- included. */
  | { readonly kind: 'unary'; readonly op: string; readonly operand: Expr; readonly at: At }
  | { readonly kind: 'postfix'; readonly op: string; readonly operand: Expr; readonly at: At }
  | { readonly kind: 'binary'; readonly op: string; readonly left: Expr; readonly right: Expr; readonly at: At }
  | { readonly kind: 'assign'; readonly op: string; readonly left: Expr; readonly right: Expr; readonly at: At }
  | { readonly kind: 'ternary'; readonly cond: Expr; readonly then: Expr; readonly otherwise: Expr; readonly at: At }
  | { readonly kind: 'sequence'; readonly items: readonly Expr[]; readonly at: At }
  | { readonly kind: 'group'; readonly expr: Expr; readonly at: At };

/** One name of a declaration: `a`, `b[3]`, `c = 1.0`. */
export interface Declarator {
  readonly name: string;
  readonly at: At;
  /** `[N]` after the name (null for `[]`). */
  readonly array?: Expr | null;
  readonly init?: Expr;
}

export type Stmt =
  | { readonly kind: 'block'; readonly body: readonly Stmt[]; readonly at: At }
  | {
      readonly kind: 'decl';
      readonly qualifiers: readonly string[];
      readonly type: TypeRef;
      readonly vars: readonly Declarator[];
      readonly at: At;
    }
  | { readonly kind: 'expr'; readonly expr: Expr; readonly at: At }
  | { readonly kind: 'if'; readonly cond: Expr; readonly then: Stmt; readonly otherwise?: Stmt; readonly at: At }
  | {
      readonly kind: 'for';
      readonly init: Stmt | null;
      readonly cond: Expr | null;
      readonly step: Expr | null;
      readonly body: Stmt;
      readonly at: At;
    }
  | { readonly kind: 'while'; readonly cond: Expr; readonly body: Stmt; readonly at: At }
  | { readonly kind: 'do'; readonly body: Stmt; readonly cond: Expr; readonly at: At }
  | { readonly kind: 'switch'; readonly subject: Expr; readonly body: readonly Stmt[]; readonly at: At }
  | { readonly kind: 'case'; readonly value: Expr | null; readonly at: At }
  | {
      readonly kind: 'jump';
      readonly word: 'return' | 'break' | 'continue' | 'discard';
      readonly value?: Expr;
      readonly at: At;
    }
  | { readonly kind: 'precision' | 'empty'; readonly at: At };

export interface Param {
  /** '' for an unnamed parameter. */
  readonly name: string;
  readonly type: TypeRef;
  readonly qualifiers: readonly string[];
  readonly array?: Expr | null;
  readonly at: At;
}

export interface FunctionDef {
  readonly kind: 'function';
  readonly name: string;
  /** Where the name is (for renaming it). */
  readonly nameAt: At;
  readonly returnType: TypeRef;
  readonly params: readonly Param[];
  readonly body: Stmt & { readonly kind: 'block' };
  readonly at: At;
  /** Offset just past the closing brace. */
  readonly end: number;
}

/** A top-level statement that is not a function definition, described for the message that refuses it. */
export interface GlobalDecl {
  readonly kind: 'global';
  /** 'a uniform declaration', 'a struct declaration', ... */
  readonly what: string;
  readonly at: At;
}

export interface CodeProgram {
  readonly statements: readonly (FunctionDef | GlobalDecl)[];
}
