/**
 * GLSL ES 3.00 tokens of a code node's text, for the code-node reader (readCode.ts). One
 * pass over the characters, no backtracking: linear in the text. Comments and white space
 * are skipped (the text itself is emitted, so nothing is lost); every token keeps its
 * offset and 1-based line and column, so problems point at the place to fix.
 */

/** What a token is: a word (identifier or keyword), a number, or an operator/punctuation. */
export type TokenKind = 'word' | 'int' | 'float' | 'op' | 'end';

export interface Token {
  readonly kind: TokenKind;
  readonly text: string;
  /** Offset of the first character in the text. */
  readonly start: number;
  readonly end: number;
  readonly line: number;
  readonly column: number;
}

/** A text the tokenizer cannot read: where and why. */
export class GlslSyntaxError extends Error {
  constructor(
    message: string,
    readonly line: number,
    readonly column: number,
  ) {
    super(message);
  }
}

const SINGLE = new Set('()[]{}.,;:?+-*/%<>=!~&|^');
// Two-character operators; `<<=` and `>>=` are `<<` and `>>` followed by `=`.
const DOUBLE = new Set([
  '++',
  '--',
  '<<',
  '>>',
  '<=',
  '>=',
  '==',
  '!=',
  '&&',
  '||',
  '^^',
  '+=',
  '-=',
  '*=',
  '/=',
  '%=',
  '&=',
  '^=',
  '|=',
]);

const isDigit = (c: number) => c >= 48 && c <= 57;
const isWordStart = (c: number) => (c >= 65 && c <= 90) || (c >= 97 && c <= 122) || c === 95;
const isWord = (c: number) => isWordStart(c) || isDigit(c);
const isHex = (c: number) => isDigit(c) || (c >= 65 && c <= 70) || (c >= 97 && c <= 102);

/** The tokens of `text`, ending with one 'end' token. Throws GlslSyntaxError on a character GLSL has no use for or an unclosed comment. */
export function tokenize(text: string): Token[] {
  const tokens: Token[] = [];
  let line = 1;
  let lineStart = 0;
  let i = 0;
  const n = text.length;
  while (i < n) {
    const c = text.charCodeAt(i);
    if (c === 10) {
      line++;
      i++;
      lineStart = i;
      continue;
    }
    if (c === 32 || c === 9 || c === 13 || c === 11 || c === 12) {
      i++;
      continue;
    }
    if (c === 47 && text.charCodeAt(i + 1) === 47) {
      const stop = text.indexOf('\n', i);
      i = stop < 0 ? n : stop;
      continue;
    }
    if (c === 47 && text.charCodeAt(i + 1) === 42) {
      const close = text.indexOf('*/', i + 2);
      if (close < 0)
        throw new GlslSyntaxError(
          'this /* comment is never closed: add */ where it should end',
          line,
          i - lineStart + 1,
        );
      for (let k = i; k < close; k++) {
        if (text.charCodeAt(k) === 10) {
          line++;
          lineStart = k + 1;
        }
      }
      i = close + 2;
      continue;
    }
    const start = i;
    const column = i - lineStart + 1;
    let kind: TokenKind;
    if (isWordStart(c)) {
      while (i < n && isWord(text.charCodeAt(i))) i++;
      kind = 'word';
    } else if (isDigit(c) || (c === 46 && isDigit(text.charCodeAt(i + 1)))) {
      kind = 'int';
      if (c === 48 && (text.charCodeAt(i + 1) | 32) === 120) {
        i += 2;
        while (i < n && isHex(text.charCodeAt(i))) i++;
      } else {
        while (i < n && isDigit(text.charCodeAt(i))) i++;
        if (text.charCodeAt(i) === 46) {
          kind = 'float';
          i++;
          while (i < n && isDigit(text.charCodeAt(i))) i++;
        }
        if ((text.charCodeAt(i) | 32) === 101) {
          const sign = text.charCodeAt(i + 1);
          const first = sign === 43 || sign === 45 ? i + 2 : i + 1;
          if (isDigit(text.charCodeAt(first))) {
            kind = 'float';
            i = first;
            while (i < n && isDigit(text.charCodeAt(i))) i++;
          }
        }
      }
      // Suffixes (u for unsigned ints, f for floats) and any letters glued on: the GLSL compiler judges them.
      while (i < n && isWord(text.charCodeAt(i))) i++;
    } else {
      if (DOUBLE.has(text.slice(i, i + 2)))
        i += (c === 60 || c === 62) && text.charCodeAt(i + 1) === c && text.charCodeAt(i + 2) === 61 ? 3 : 2;
      else if (SINGLE.has(text[i])) i++;
      else {
        const ch = text.codePointAt(i) ?? c;
        const shown =
          ch >= 33 && ch < 127
            ? `"${String.fromCodePoint(ch)}"`
            : `U+${ch.toString(16).toUpperCase().padStart(4, '0')}`;
        throw new GlslSyntaxError(
          `unexpected character ${shown}: GLSL has no use for it outside a comment`,
          line,
          column,
        );
      }
      kind = 'op';
    }
    tokens.push({ kind, text: text.slice(start, i), start, end: i, line, column });
  }
  tokens.push({ kind: 'end', text: '', start: n, end: n, line, column: n - lineStart + 1 });
  return tokens;
}
