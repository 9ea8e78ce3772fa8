/**
 * Hostile user strings for injection tests: GLSL fragments that would change a program
 * if spliced into it (comment closers, declarations, main, directives, line
 * continuations), newlines, control and unicode characters. HOSTILE_STRINGS draws the
 * same choices as PLAIN_STRINGS, so a plan builds the same graph with either.
 */
import fc from 'fast-check';
import { RESERVED_KEYS } from '../../../src/graph/reservedKeys';
import type { Choices } from './choices';
import { PLAIN_STRINGS, type Strings } from './wellFormedGraph';

/** Text that means something to GLSL or to a terminal. */
export const GLSL_FRAGMENTS = [
  '*/ uniform float x; void main(){} /*',
  '\nuniform float injected;\nvoid main() { tg_fragColor = vec4(1.0); }\n',
  '\\\n#define float int\n',
  '#define main evil',
  '#version 100',
  '// \\',
  '/*',
  '*/',
  '"); } void main() { /*',
  'tg_fragColor = vec4(1.0, 0.0, 0.0, 1.0);',
  'n0_perlin3',
  'u_n0_scale',
  'c0_0',
  'gl_FragColor',
  'main',
  '\r\n#line 1\r\n',
  '\u0000',
  '\u2028\u2029',
  '\u001b[2J',
  '<img src=x onerror=alert(1)>',
  '${x}`',
  "'; DROP TABLE graphs; --",
  '🎨 é \u202e',
];

/** One hostile string. */
export const hostileText: fc.Arbitrary<string> = fc.oneof(
  fc.constantFrom(...GLSL_FRAGMENTS),
  fc.string({ unit: 'binary', minLength: 1, maxLength: 30 }),
  fc.array(fc.constantFrom(...GLSL_FRAGMENTS), { minLength: 2, maxLength: 4 }).map((parts) => parts.join('')),
);

/** Ids within ID_PATTERN that are GLSL words or generated names, behind a zero-padded index so they sort like the plain ids. */
const ID_WORDS = [
  'main',
  'void',
  'float',
  'uniform',
  'gl_FragColor',
  'tg_position',
  'u_n0_x',
  'c0_0',
  'n1_add',
  'g0',
  '-',
  '_',
  '__',
  'define',
  'x--y',
];

/** A Strings that writes `pool`'s hostile texts wherever a user string goes. */
export function hostileStrings(pool: readonly string[]): Strings {
  const text = (k: number) => pool[k % pool.length];
  const pad = (i: number) => String(i).padStart(4, '0');
  return {
    label: (ch) => (ch.chance(0.3) ? text(ch.int(100)) : undefined),
    groupName: (ch) => text(ch.int(100)),
    // Unique per side (the index), and never a reserved key: interface names are also parameter keys.
    interfaceName: (_ch, i) => (RESERVED_KEYS.has(text(i)) ? `${text(i)}!` : `${text(i)}#${i}`),
    docName: (ch) => (ch.chance(0.5) ? text(7) : undefined),
    code: PLAIN_STRINGS.code,
    nodeId: (i) => `${pad(i)}${ID_WORDS[i % ID_WORDS.length]}`,
    edgeId: (i) => `${pad(i)}${ID_WORDS[(i + 3) % ID_WORDS.length]}`,
    groupId: (i) => `${pad(i)}${ID_WORDS[(i + 7) % ID_WORDS.length]}`,
    extraParams: (ch: Choices) => {
      if (!ch.chance(0.1)) return {};
      const key = text(3);
      return RESERVED_KEYS.has(key) ? {} : { [key]: 1 };
    },
  };
}

/** Comments with hostile content added to a code node's text: a line comment before it and a block comment after the first line. */
export function commentedCode(pool: readonly string[]): Strings['code'] {
  // What a comment cannot hold and stay a comment: a line break ends a line comment (so
  // does a backslash at its end: line continuation, tested on its own), */ ends a block.
  // Control characters are refused anywhere in a code node (graph/codeText.ts: NUL ends the
  // text for GLSL compilers, a lone CR ends a // comment early); tested on their own.
  const line = (s: string) =>
    s
      .replace(/[\r\n\u2028\u2029]/g, ' ')
      .replace(/[\u0000-\u0008\u000b-\u001f\u007f]/g, '')
      .replace(/\\+$/, '');
  // Block comments stay on one line too: the compiler refuses a line starting with # even
  // inside a block comment (conservative: the parser keeps directives as opaque lines).
  const block = (s: string) => line(s).replace(/\*\//g, '* /');
  // A counter, not the choice sequence: the graph must come out the same as without comments.
  let k = 0;
  const next = () => pool[k++ % pool.length];
  return (_ch, code) => {
    const first = code.indexOf('\n');
    const head = `// ${line(next())}\n`;
    const body =
      first < 0
        ? `${code} /* ${block(next())} */`
        : `${code.slice(0, first)} /* ${block(next())} */${code.slice(first)}`;
    return head + body;
  };
}
