/**
 * A node's GLSL drawn inside its code box. Until the text would be readable (9 px on
 * screen) the box is a placeholder that says so ("GLSL · 12 lines"); from there the real
 * text fades in, coloured by the same grammar CodeMirror uses once the code becomes editable.
 */
import { CODE_LINE } from '../layout';
import type { NodeLayout } from '../layout';
import { tokenizeGlsl, type CodeToken } from '../glslLanguage';
import { codeTextAlpha, MIN_TEXT_PX } from '../semanticZoom';
import { CODE_COLORS, COLORS, FONT_MONO, FONT_SANS } from '../theme';
import { fitText, roundRect } from './canvasUtil';

const tokenCache = new Map<string, CodeToken[][]>();

/** Tokenized lines of a code text (cached: library texts are shared by many nodes). */
export function codeLines(text: string): CodeToken[][] {
  let lines = tokenCache.get(text);
  if (!lines) {
    if (tokenCache.size > 500) tokenCache.clear();
    lines = tokenizeGlsl(text);
    tokenCache.set(text, lines);
  }
  return lines;
}

/** The colour of a token style. */
export function tokenColor(style: string): string {
  switch (style) {
    case 'keyword':
      return CODE_COLORS.keyword;
    case 'type':
      return CODE_COLORS.type;
    case 'builtin':
      return CODE_COLORS.builtin;
    case 'number':
    case 'atom':
      return CODE_COLORS.number;
    case 'comment':
      return CODE_COLORS.comment;
    case 'operator':
      return CODE_COLORS.operator;
    case 'meta':
      return CODE_COLORS.preprocessor;
    case 'def':
      return CODE_COLORS.function;
    default:
      return CODE_COLORS.plain;
  }
}

const ADVANCE = 0.6;

/** Draws the code box; `mounted` when CodeMirror shows the text (only the box is drawn); `errorLines` are 1-based lines in the code. */
export function drawCode(
  ctx: CanvasRenderingContext2D,
  l: NodeLayout,
  zoom: number,
  mounted: boolean,
  errorLines: readonly number[],
): void {
  const code = l.code;
  if (!code) return;
  const { x, y, w, h } = code.rect;
  ctx.beginPath();
  roundRect(ctx, x, y, w, h, 3);
  ctx.fillStyle = COLORS.codeBg;
  ctx.fill();
  ctx.lineWidth = 1 / zoom;
  ctx.strokeStyle = errorLines.length ? COLORS.error : '#0e0e10';
  ctx.stroke();
  if (mounted) return;
  const font = code.font;
  const lh = font * CODE_LINE;
  const lines = codeLines(code.text);
  const tA = codeTextAlpha(font, zoom);
  const x0 = x + 4,
    y0 = y + 4;
  ctx.save();
  ctx.beginPath();
  ctx.rect(x, y, w, h);
  ctx.clip();
  const maxLines = Math.min(lines.length, Math.ceil((h - 4) / lh));
  // Until the code is readable (CODE_TEXT_PX), the box says what it holds at a readable screen size.
  if (tA < 0.4) drawPlaceholder(ctx, code.rect, lines.length, code.editable, zoom, 1 - tA / 0.4);
  if (tA > 0.01) {
    ctx.globalAlpha = tA;
    ctx.font = `${font}px ${FONT_MONO}`;
    ctx.textBaseline = 'middle';
    ctx.textAlign = 'left';
    for (let i = 0; i < maxLines; i++) {
      let col = 0;
      for (const t of lines[i]) {
        ctx.fillStyle = tokenColor(t.style);
        ctx.fillText(t.text, x0 + col * font * ADVANCE, y0 + i * lh + lh / 2);
        col += t.text.length;
      }
    }
  }
  ctx.globalAlpha = 1;
  for (const line of errorLines) {
    if (line < 1 || line > maxLines) continue;
    const ly = y0 + line * lh - lh * 0.12;
    ctx.strokeStyle = COLORS.error;
    ctx.lineWidth = Math.max(0.25, 1.2 / zoom);
    ctx.beginPath();
    const len =
      Math.max(
        8,
        lines[line - 1].reduce((n, t) => n + t.text.length, 0),
      ) *
      font *
      ADVANCE;
    const step = font * 0.5;
    for (let sx = 0; sx <= len; sx += step) ctx.lineTo(x0 + sx, ly + ((sx / step) % 2 === 0 ? 0 : font * 0.18));
    ctx.stroke();
  }
  ctx.restore();
  if (code.button && zoom * code.button.h >= 10) {
    const b = code.button;
    ctx.beginPath();
    roundRect(ctx, b.x, b.y, b.w, b.h, 1.5);
    ctx.fillStyle = '#3b5f9e';
    ctx.fill();
    // its label once readable; before that a pencil mark (shapes, not tiny text)
    if (b.h * BUTTON_TEXT * zoom >= MIN_TEXT_PX) {
      ctx.fillStyle = '#fff';
      ctx.font = `500 ${b.h * BUTTON_TEXT}px ${FONT_SANS}`;
      ctx.textAlign = 'center';
      ctx.textBaseline = 'middle';
      ctx.fillText('Edit as code', b.x + b.w / 2, b.y + b.h / 2 + 0.2);
    } else drawPencil(ctx, b.x + b.w / 2, b.y + b.h / 2, b.h * 0.32);
  }
}

const BUTTON_TEXT = 0.62;

/** "GLSL · 12 lines" centred in the box at 10 screen px, when the box is big enough on screen to hold it. */
function drawPlaceholder(
  ctx: CanvasRenderingContext2D,
  r: { x: number; y: number; w: number; h: number },
  lines: number,
  editable: boolean,
  zoom: number,
  alpha: number,
): void {
  const px = 10;
  if (r.h * zoom < px + 6 || alpha < 0.02) return;
  const short = `GLSL · ${lines} line${lines === 1 ? '' : 's'}`;
  const long = `${short} · zoom in to ${editable ? 'edit' : 'read'}`;
  ctx.font = `${px / zoom}px ${FONT_SANS}`;
  const room = r.w - 12 / zoom;
  const text = ctx.measureText(long).width <= room ? long : fitText(ctx, short, room);
  if (!text) return;
  const a = ctx.globalAlpha;
  ctx.globalAlpha = a * alpha;
  ctx.fillStyle = COLORS.textFaint;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.fillText(text, r.x + r.w / 2, r.y + r.h / 2);
  ctx.globalAlpha = a;
}

function drawPencil(ctx: CanvasRenderingContext2D, cx: number, cy: number, s: number): void {
  ctx.beginPath();
  ctx.moveTo(cx - s, cy + s);
  ctx.lineTo(cx + s * 0.7, cy - s * 0.7);
  ctx.strokeStyle = '#fff';
  ctx.lineWidth = s * 0.45;
  ctx.stroke();
}
