/**
 * Prefixes every name a GLSL text declares at file scope (functions, variables, uniforms,
 * structs), so two graphs and their host's own code can share one shader. One pass over
 * the tokens of glslTokens.ts, linear in the text: a full parse (glslFunction used the
 * PEG parser's scope index) took seconds and hundreds of MB for a large code node.
 *
 * Every occurrence of a declared name is renamed, locals that shadow it included: the
 * local and the global get the same new name, so the shadowing, and the program's meaning,
 * are unchanged. Struct members and `.field` accesses are left alone, and so is every name
 * the text does not declare (built-ins, swizzles, keywords).
 */
import { tokenize, type Token } from './glslTokens';
import { isReserved } from './readCode';

/** `text` with `prefix` before every name it declares at file scope; comments and layout kept. */
export function prefixGlobals(text: string, prefix: string): string {
  const tokens = tokenize(text);
  const structBodies = new Set<number>();
  const names = fileScopeNames(tokens, structBodies);
  const out: string[] = [];
  let last = 0;
  // One entry per open brace: whether it opened a struct body (whose members keep their names).
  const open: boolean[] = [];
  let inStruct = 0;
  tokens.forEach((t, i) => {
    if (t.text === '{') {
      const struct = structBodies.has(i);
      open.push(struct);
      if (struct) inStruct++;
    } else if (t.text === '}' && open.pop()) inStruct--;
    if (t.kind !== 'word' || !names.has(t.text) || inStruct > 0 || tokens[i - 1]?.text === '.') return;
    out.push(text.slice(last, t.start), prefix, t.text);
    last = t.end;
  });
  out.push(text.slice(last));
  return out.join('');
}

/**
 * The names declared at file scope: `T name(` (a function), `T name;`, `T name =`,
 * `T name[`, `, name` in a declaration list, `struct name {` and `} name;` after a struct.
 * Fills `structBodies` with the indices of the `{` that open struct bodies.
 */
function fileScopeNames(tokens: readonly Token[], structBodies: Set<number>): Set<string> {
  const names = new Set<string>();
  let braces = 0;
  let parens = 0;
  let lastStructClose = -1;
  const open: number[] = [];
  for (let i = 0; i < tokens.length; i++) {
    const t = tokens[i];
    if (t.text === '{') {
      if (braces === 0 && tokens[i - 2]?.text === 'struct') structBodies.add(i);
      open.push(i);
      braces++;
      continue;
    }
    if (t.text === '}') {
      const from = open.pop();
      braces = Math.max(0, braces - 1);
      if (braces === 0 && from !== undefined && structBodies.has(from)) lastStructClose = i;
      continue;
    }
    if (t.text === '(') parens++;
    else if (t.text === ')') parens = Math.max(0, parens - 1);
    if (braces > 0 || parens > 0 || t.kind !== 'word' || isReserved(t.text)) continue;
    const before = tokens[i - 1];
    const after = tokens[i + 1]?.text;
    if (before?.text === 'struct') names.add(t.text);
    else if (
      before?.kind === 'word' &&
      (after === '(' || after === ';' || after === '=' || after === '[' || after === ',')
    )
      names.add(t.text);
    else if (before?.text === ',' && (after === ';' || after === '=' || after === '[' || after === ','))
      names.add(t.text);
    else if (i - 1 === lastStructClose && (after === ';' || after === '[' || after === ',')) names.add(t.text);
  }
  return names;
}
