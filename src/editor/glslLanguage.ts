/**
 * GLSL ES 3.00 for CodeMirror 6 (a stream language built on the legacy C-like mode) and a
 * tokenizer that drives the same grammar for the canvas, so code drawn on a node and the
 * editor that replaces it when zoomed in are coloured identically.
 */
import { StreamLanguage, StringStream, type StreamParser } from '@codemirror/language';
import { clike } from '@codemirror/legacy-modes/mode/clike';

const words = (s: string): Record<string, boolean> =>
  Object.fromEntries(
    s
      .split(/\s+/)
      .filter(Boolean)
      .map((w) => [w, true]),
  );

/** The GLSL ES 3.00 stream parser: keywords, types, built-in functions and the tg_ interface. */
export const glslMode: StreamParser<unknown> = clike({
  name: 'glsl',
  keywords: words(
    'const uniform in out inout centroid flat smooth layout precision highp mediump lowp invariant break continue discard return for while do if else switch case default struct',
  ),
  types: words(
    'float int uint bool void vec2 vec3 vec4 ivec2 ivec3 ivec4 uvec2 uvec3 uvec4 bvec2 bvec3 bvec4 mat2 mat3 mat4 mat2x2 mat2x3 mat2x4 mat3x2 mat3x3 mat3x4 mat4x2 mat4x3 mat4x4 sampler2D sampler3D samplerCube genType',
  ),
  blockKeywords: words('for while do if else switch struct'),
  builtin: words(
    'radians degrees sin cos tan asin acos atan sinh cosh tanh asinh acosh atanh pow exp log exp2 log2 sqrt inversesqrt ' +
      'abs sign floor trunc round roundEven ceil fract mod modf min max clamp mix step smoothstep isnan isinf ' +
      'floatBitsToInt floatBitsToUint intBitsToFloat uintBitsToFloat packHalf2x16 unpackHalf2x16 ' +
      'length distance dot cross normalize faceforward reflect refract matrixCompMult outerProduct transpose determinant inverse ' +
      'lessThan lessThanEqual greaterThan greaterThanEqual equal notEqual any all not texture textureLod texelFetch dFdx dFdy fwidth ' +
      'tg_position tg_normal tg_uv tg_time tg_footprint tg_pixel_dx tg_pixel_dy tg_fragColor',
  ),
  atoms: words('true false gl_FragCoord gl_FrontFacing gl_PointCoord'),
  indentSwitch: false,
  hooks: {
    '#': (stream: StringStream) => {
      stream.skipToEnd();
      return 'meta';
    },
  },
}) as StreamParser<unknown>;

/** The CodeMirror language for GLSL. */
export const glslLanguage = StreamLanguage.define(glslMode);

/** A run of text with one style (the stream parser's token name, or '' for plain). */
export interface CodeToken {
  readonly text: string;
  readonly style: string;
}

/** Splits GLSL text into styled tokens, line by line (tabs become 4 spaces). */
export function tokenizeGlsl(text: string): CodeToken[][] {
  const state = glslMode.startState ? glslMode.startState(4) : {};
  const lines: CodeToken[][] = [];
  for (const raw of text.split('\n')) {
    const line = raw.replace(/\t/g, '    ');
    const tokens: CodeToken[] = [];
    if (line.trim() === '') {
      glslMode.blankLine?.(state, 4);
      lines.push(tokens);
      continue;
    }
    const stream = new StringStream(line, 4, 4);
    while (!stream.eol()) {
      const style = glslMode.token(stream, state) ?? '';
      const t = stream.current();
      if (t === '') {
        stream.next(); // a parser that consumed nothing must not stall us
        continue;
      }
      const last = tokens[tokens.length - 1];
      if (last && last.style === style) tokens[tokens.length - 1] = { text: last.text + t, style };
      else tokens.push({ text: t, style });
      stream.start = stream.pos;
    }
    lines.push(tokens);
  }
  return lines;
}
