/** A problem in a code node's text, at a 1-based line of that text. */
export interface CodeProblem {
  readonly code:
    | 'code-syntax'
    | 'code-forbidden'
    | 'code-empty'
    | 'code-undeclared'
    | 'code-annotation'
    | 'code-too-large'
    | 'code-internal'
    | 'code-arguments';
  readonly message: string;
  readonly line: number;
}
