/**
 * JSON text -> value, with syntax errors located by line and column. The engine's
 * JSON.parse does the parsing; on failure a small scanner finds where and why, because
 * engines word (and position) their errors differently, and some give no position at all.
 */
import type { Diagnostic } from './diagnostic';

/** The parsed value, or a syntax error with its position. */
export type JsonTextResult =
  { readonly ok: true; readonly value: unknown } | { readonly ok: false; readonly diagnostic: Diagnostic };

/** Parses JSON text (a leading byte-order mark is allowed); never throws. */
export function parseJsonText(text: string): JsonTextResult {
  const body = text.charCodeAt(0) === 0xfeff ? text.slice(1) : text;
  try {
    return { ok: true, value: JSON.parse(body) as unknown };
  } catch (error) {
    const found = locateJsonError(body);
    if (found === null) {
      const reason = error instanceof Error ? error.message : String(error);
      return {
        ok: false,
        diagnostic: {
          severity: 'error',
          code: 'json-syntax',
          message: `could not read the JSON text: ${reason}`,
          jsonPath: [],
        },
      };
    }
    const { line, column } = lineAndColumn(body, found.offset);
    return {
      ok: false,
      diagnostic: {
        severity: 'error',
        code: 'json-syntax',
        message: `JSON syntax error at line ${line}, column ${column} (offset ${found.offset}): ${found.message}`,
        jsonPath: [],
        line,
      },
    };
  }
}

/** 1-based line and column of an offset. */
export function lineAndColumn(text: string, offset: number): { line: number; column: number } {
  let line = 1;
  let start = 0;
  for (let i = 0; i < offset && i < text.length; i++) {
    if (text.charCodeAt(i) === 10) {
      line++;
      start = i + 1;
    }
  }
  return { line, column: offset - start + 1 };
}

interface Open {
  readonly kind: '{' | '[';
  readonly offset: number;
}

/** The first syntax error in JSON text, or null when it is valid. Iterative, so deep nesting cannot overflow the stack. */
export function locateJsonError(text: string): { offset: number; message: string } | null {
  const stack: Open[] = [];
  let i = 0;
  let state: 'value' | 'key' | 'after' = 'value';
  const fail = (offset: number, message: string) => ({ offset, message });
  const skipSpace = () => {
    while (i < text.length && (text[i] === ' ' || text[i] === '\t' || text[i] === '\n' || text[i] === '\r')) i++;
  };
  const truncated = (what: string) => {
    const top = stack[stack.length - 1];
    if (!top) return fail(text.length, `unexpected end of the text: expected ${what}; the file looks truncated`);
    const at = lineAndColumn(text, top.offset);
    const name = top.kind === '{' ? "'}' to close the object" : "']' to close the array";
    return fail(
      text.length,
      `unexpected end of the text: expected ${what} (and ${name} opened at line ${at.line}, column ${at.column}); the file looks truncated`,
    );
  };
  for (;;) {
    skipSpace();
    if (state === 'value') {
      if (i >= text.length) return truncated('a value');
      const c = text[i];
      if (c === '{' || c === '[') {
        stack.push({ kind: c, offset: i });
        i++;
        skipSpace();
        if (text[i] === (c === '{' ? '}' : ']')) {
          stack.pop();
          i++;
          state = 'after';
        } else state = c === '{' ? 'key' : 'value';
        continue;
      }
      const end =
        c === '"'
          ? scanString(text, i)
          : c === '-' || (c >= '0' && c <= '9')
            ? scanNumber(text, i)
            : scanLiteral(text, i);
      if (typeof end !== 'number')
        return end.offset >= text.length ? truncated(end.expected) : fail(end.offset, end.message);
      i = end;
      state = 'after';
    } else if (state === 'key') {
      if (i >= text.length) return truncated('a property name');
      if (text[i] !== '"') {
        const hint =
          text[i] === '}'
            ? ' (a trailing comma is not allowed in JSON)'
            : text[i] === "'"
              ? ' (JSON needs double quotes)'
              : '';
        return fail(i, `expected a property name in double quotes, got ${show(text[i])}${hint}`);
      }
      const end = scanString(text, i);
      if (typeof end !== 'number')
        return end.offset >= text.length ? truncated(end.expected) : fail(end.offset, end.message);
      i = end;
      skipSpace();
      if (i >= text.length) return truncated("':'");
      if (text[i] !== ':') return fail(i, `expected ':' after the property name, got ${show(text[i])}`);
      i++;
      state = 'value';
    } else {
      const top = stack[stack.length - 1];
      if (!top) return i >= text.length ? null : fail(i, `unexpected ${show(text[i])} after the end of the JSON value`);
      const close = top.kind === '{' ? '}' : ']';
      const what = top.kind === '{' ? 'a property value' : 'an array element';
      if (i >= text.length) return truncated(`',' or '${close}'`);
      if (text[i] === ',') {
        i++;
        skipSpace();
        if (top.kind === '[' && text[i] === ']')
          return fail(i, "unexpected ']' after ',' (a trailing comma is not allowed in JSON)");
        state = top.kind === '{' ? 'key' : 'value';
      } else if (text[i] === close) {
        stack.pop();
        i++;
      } else return fail(i, `expected ',' or '${close}' after ${what}, got ${show(text[i])}`);
    }
  }
}

type ScanError = { offset: number; message: string; expected: string };

function scanString(text: string, start: number): number | ScanError {
  let i = start + 1;
  while (i < text.length) {
    const code = text.charCodeAt(i);
    if (code === 34) return i + 1;
    if (code < 0x20)
      return {
        offset: i,
        message: 'control character inside a string: write it as an escape such as \\n',
        expected: "'\"'",
      };
    if (code === 92) {
      const e = text[i + 1];
      if (e === undefined) break;
      if (e === 'u') {
        if (!/^[0-9a-fA-F]{4}$/.test(text.slice(i + 2, i + 6))) {
          if (i + 6 > text.length) break;
          return { offset: i, message: 'bad \\u escape: expected four hex digits', expected: 'hex digits' };
        }
        i += 6;
        continue;
      }
      if (!'"\\/bfnrt'.includes(e))
        return { offset: i, message: `bad escape \\${e} in a string`, expected: 'an escape' };
      i += 2;
      continue;
    }
    i++;
  }
  return { offset: text.length, message: 'unterminated string', expected: "'\"' to end the string" };
}

function scanNumber(text: string, start: number): number | ScanError {
  const m = /^-?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?/.exec(text.slice(start, start + 400));
  if (m === null) {
    const next = start + 1;
    return next >= text.length
      ? { offset: next, message: 'expected a digit', expected: 'a digit' }
      : { offset: start, message: `bad number: expected a digit after '-'`, expected: 'a digit' };
  }
  const end = start + m[0].length;
  const next = text[end];
  if (next === '.' || next === 'e' || next === 'E') {
    const offset = end + 1 >= text.length ? text.length : end;
    return { offset, message: `bad number: '${next}' must be followed by digits`, expected: 'a digit' };
  }
  return end;
}

function scanLiteral(text: string, start: number): number | ScanError {
  for (const word of ['true', 'false', 'null']) {
    if (text.startsWith(word, start)) return start + word.length;
    if (start + word.length > text.length && word.startsWith(text.slice(start)))
      return { offset: text.length, message: '', expected: `'${word}'` };
  }
  const c = text[start];
  const hint =
    c === "'"
      ? ' (JSON strings need double quotes)'
      : c === '}' || c === ']'
        ? ' (a trailing comma is not allowed in JSON)'
        : '';
  return {
    offset: start,
    message: `expected a value (object, array, string, number, true, false or null), got ${show(c)}${hint}`,
    expected: 'a value',
  };
}

function show(c: string | undefined): string {
  if (c === undefined) return 'the end of the text';
  const code = c.charCodeAt(0);
  return code < 0x20 || code === 0x7f ? `character U+${code.toString(16).padStart(4, '0')}` : `'${c}'`;
}
