/**
 * Characters a code node's GLSL may not contain. The compiler checks a code node with a
 * GLSL parser and then hands the same text to a GLSL compiler (glslang, the browser's,
 * Mesa's); where the two would read the text differently, code the checks never saw
 * would run. Three such cases: a backslash before a line break (a line continuation:
 * GLSL compilers join the lines, so a `//` comment swallows the next line, which the
 * parser treats as code, or hides a `/*` that the parser honours), a carriage return
 * not followed by a line feed (GLSL compilers end a `//` comment there, the parser does
 * not), and NUL (GLSL compilers and drivers stop reading at it). Other control
 * characters have no place in GLSL either.
 */

/** A problem in a code node's text: what and at which 1-based line. */
export interface CodeTextProblem {
  readonly line: number;
  readonly message: string;
}

/** The first character problem in `code`, or null when it has none. */
export function codeTextProblem(code: string): CodeTextProblem | null {
  let line = 1;
  for (let i = 0; i < code.length; i++) {
    const c = code.charCodeAt(i);
    if (c === 10) {
      line++;
      continue;
    }
    if (c === 92) {
      const next = code.charCodeAt(i + 1);
      if (Number.isNaN(next) || next === 10 || next === 13) {
        return {
          line,
          message:
            'a backslash at the end of a line (a line continuation) is not allowed in a code node: GLSL compilers join the two lines, so what the checks read is not what would run; remove the backslash',
        };
      }
      continue;
    }
    if (c === 13) {
      if (code.charCodeAt(i + 1) !== 10)
        return {
          line,
          message:
            'a carriage return that is not part of a CR LF line break is not allowed in a code node: GLSL compilers end a line there, the checks do not; use LF or CR LF line breaks',
        };
      continue;
    }
    // Tab, vertical tab and form feed are GLSL white space.
    if ((c < 32 && c !== 9 && c !== 11 && c !== 12) || c === 127) {
      return {
        line,
        message: `control character U+${c.toString(16).padStart(4, '0').toUpperCase()} is not allowed in a code node${c === 0 ? ' (GLSL compilers stop reading at NUL)' : ''}: delete it`,
      };
    }
  }
  return null;
}
