/** Parameter widgets drawn on the node (Blender-style): sliders, numbers, vectors, colours, ramps, enums, toggles, seeds. */
import type { RampValue } from '../../graph/types';
import { ROW_H, type WidgetLayout } from '../layout';
import { COLORS, FONT_SANS } from '../theme';
import { componentOf, formatNumber, implicitName, isInteger, sliderRange } from '../widgetValues';
import { fitText, colorToCss, roundRect } from './canvasUtil';
import { textAlpha, WIDGET_FONT } from '../semanticZoom';

const FONT = WIDGET_FONT;
/** The smallest widget text (a vector field's axis letters), world units. */
const WIDGET_MIN_FONT = FONT - 1.5;
const AXES = ['X', 'Y', 'Z', 'W'];

function box(ctx: CanvasRenderingContext2D, x: number, y: number, w: number, h: number, fill: string): void {
  ctx.beginPath();
  roundRect(ctx, x, y, w, h, Math.min(3.5, h / 2));
  ctx.fillStyle = fill;
  ctx.fill();
}

function text(
  ctx: CanvasRenderingContext2D,
  s: string,
  x: number,
  y: number,
  align: CanvasTextAlign,
  color: string,
  maxW: number,
): void {
  // widget shapes stay visible further out than their text, which fades by its own size and is dropped once unreadable
  const px = Number(/(\d+(?:\.\d+)?)px/.exec(ctx.font)?.[1] ?? FONT);
  const opacity = textAlpha(px, textZoom);
  if (opacity < 0.02) return;
  const a = ctx.globalAlpha;
  ctx.globalAlpha = a * opacity;
  drawText(ctx, s, x, y, align, color, maxW);
  ctx.globalAlpha = a;
}

let textZoom = 1;

/** Sets the zoom widget text is drawn at (semantic zoom: each text fades in once its size on screen is readable). */
export function setWidgetTextZoom(zoom: number): void {
  textZoom = zoom;
}

function drawText(
  ctx: CanvasRenderingContext2D,
  s: string,
  x: number,
  y: number,
  align: CanvasTextAlign,
  color: string,
  maxW: number,
): void {
  ctx.textAlign = align;
  ctx.fillStyle = color;
  ctx.fillText(fitText(ctx, s, maxW), x, y);
}

/** Whether a value is a colour ramp. */
export function isRamp(v: unknown): v is RampValue {
  return typeof v === 'object' && v !== null && 'stops' in v;
}

/** Fills `ctx` with a ramp's gradient over a rectangle. */
export function fillRamp(
  ctx: CanvasRenderingContext2D,
  ramp: RampValue,
  x: number,
  y: number,
  w: number,
  h: number,
): void {
  const stops = [...ramp.stops].sort((a, b) => a.pos - b.pos);
  const g = ctx.createLinearGradient(x, 0, x + w, 0);
  if (stops.length === 0) g.addColorStop(0, '#000');
  stops.forEach((s, i) => {
    const pos = Math.min(1, Math.max(0, s.pos));
    g.addColorStop(pos, colorToCss(s.color));
    // constant interpolation: hold each colour until the next stop
    if (ramp.interpolation === 'constant' && i + 1 < stops.length)
      g.addColorStop(Math.min(1, Math.max(pos, stops[i + 1].pos - 1e-4)), colorToCss(s.color));
  });
  ctx.fillStyle = g;
  ctx.fillRect(x, y, w, h);
}

/** Draws one widget; `hot` when the pointer is over it. */
export function drawWidget(ctx: CanvasRenderingContext2D, w: WidgetLayout, zoom: number, hot: boolean): void {
  const { x, y, w: width, h } = w.rect;
  const cy = y + h / 2 + 0.5;
  ctx.font = `${FONT}px ${FONT_SANS}`;
  ctx.textBaseline = 'middle';
  const bg = hot ? COLORS.widgetHover : COLORS.widget;
  const label = w.label;
  switch (w.kind) {
    case 'label':
      text(ctx, label, x + 2, cy, 'left', COLORS.textDim, width);
      return;
    case 'slider': {
      const v = componentOf(w.value, 0);
      const [lo, hi] = sliderRange(w.spec);
      const t = Math.min(1, Math.max(0, (v - lo) / (hi - lo)));
      box(ctx, x, y, width, h, bg);
      ctx.save();
      ctx.beginPath();
      roundRect(ctx, x, y, width, h, Math.min(3.5, h / 2));
      ctx.clip();
      ctx.fillStyle = COLORS.widgetFill;
      ctx.fillRect(x, y, width * t, h);
      ctx.restore();
      const value = formatNumber(v, isInteger(w));
      text(ctx, value, x + width - 6, cy, 'right', COLORS.widgetText, width * 0.45);
      text(ctx, label, x + 6, cy, 'left', COLORS.widgetText, width - 12 - ctx.measureText(value).width);
      return;
    }
    case 'number':
    case 'seed': {
      box(ctx, x, y, width, h, bg);
      const dice = w.kind === 'seed' ? h : 0;
      const value = formatNumber(componentOf(w.value, 0), isInteger(w));
      text(ctx, value, x + width - 6 - dice, cy, 'right', COLORS.widgetText, width * 0.45);
      text(ctx, label, x + 6, cy, 'left', COLORS.textDim, width - 16 - dice - ctx.measureText(value).width);
      if (dice) drawDice(ctx, x + width - h, y, h, zoom);
      return;
    }
    case 'vector': {
      ctx.fillStyle = COLORS.textDim;
      text(ctx, label, x + 2, y - ROW_H / 2 + 1, 'left', COLORS.textDim, width);
      const implicit = implicitName(w.spec);
      if (implicit) {
        // unconnected, the node reads this coordinate, not the (unused) stored value
        text(ctx, implicit, x + 6, cy, 'left', COLORS.textDim, width - 12);
        return;
      }
      const n = Math.max(1, w.size);
      const gap = 2;
      const fw = (width - gap * (n - 1)) / n;
      for (let i = 0; i < n; i++) {
        const fx = x + i * (fw + gap);
        box(ctx, fx, y, fw, h, bg);
        ctx.font = `${WIDGET_MIN_FONT}px ${FONT_SANS}`;
        text(ctx, AXES[i] ?? '', fx + 4, cy, 'left', COLORS.textFaint, 10);
        ctx.font = `${FONT}px ${FONT_SANS}`;
        text(ctx, formatNumber(componentOf(w.value, i)), fx + fw - 4, cy, 'right', COLORS.widgetText, fw - 14);
      }
      return;
    }
    case 'color': {
      text(ctx, label, x + 2, cy, 'left', COLORS.textDim, width * 0.45);
      const sx = x + width * 0.45,
        sw = width * 0.55;
      drawChecker(ctx, sx, y, sw, h);
      ctx.beginPath();
      roundRect(ctx, sx, y, sw, h, 3);
      ctx.fillStyle = Array.isArray(w.value) ? colorToCss(w.value as readonly number[]) : '#000';
      ctx.fill();
      ctx.lineWidth = 1 / zoom;
      ctx.strokeStyle = hot ? '#888' : '#111';
      ctx.stroke();
      return;
    }
    case 'ramp': {
      text(ctx, label, x + 2, y - ROW_H / 2 + 1, 'left', COLORS.textDim, width);
      const barH = h - 7;
      drawChecker(ctx, x, y, width, barH);
      if (isRamp(w.value)) {
        fillRamp(ctx, w.value, x, y, width, barH);
        for (const s of w.value.stops) {
          const sx = x + Math.min(1, Math.max(0, s.pos)) * width;
          ctx.beginPath();
          ctx.moveTo(sx, y + barH - 1);
          ctx.lineTo(sx + 3.5, y + h);
          ctx.lineTo(sx - 3.5, y + h);
          ctx.closePath();
          ctx.fillStyle = colorToCss([...s.color.slice(0, 3), 1]);
          ctx.fill();
          ctx.lineWidth = 1 / zoom;
          ctx.strokeStyle = '#ddd';
          ctx.stroke();
        }
      }
      ctx.lineWidth = 1 / zoom;
      ctx.strokeStyle = hot ? '#888' : '#111';
      ctx.strokeRect(x, y, width, barH);
      return;
    }
    case 'enum': {
      box(ctx, x, y, width, h, bg);
      const options = w.setting
        ? w.setting.options.map((o) => ({ value: o.value, label: o.label }))
        : (w.spec.options ?? []).map((o) => ({ value: String(o.value), label: o.label }));
      const current = options.find((o) => o.value === String(w.value))?.label ?? String(w.value);
      text(ctx, '▾', x + width - 6, cy, 'right', COLORS.textDim, 10);
      text(ctx, `${label}: ${current}`, x + 6, cy, 'left', COLORS.widgetText, width - 20);
      return;
    }
    case 'toggle': {
      const on = w.value === true || w.value === 1;
      box(ctx, x + 1, y + 2, h - 4, h - 4, on ? COLORS.widgetFill : bg);
      if (on) {
        ctx.strokeStyle = '#fff';
        ctx.lineWidth = 1.6;
        ctx.beginPath();
        ctx.moveTo(x + 4, cy);
        ctx.lineTo(x + h / 2 - 0.5, y + h - 5);
        ctx.lineTo(x + h - 5, y + 4.5);
        ctx.stroke();
      }
      text(ctx, label, x + h + 3, cy, 'left', COLORS.widgetText, width - h - 4);
      return;
    }
  }
}

function drawChecker(ctx: CanvasRenderingContext2D, x: number, y: number, w: number, h: number): void {
  ctx.fillStyle = '#777';
  ctx.fillRect(x, y, w, h);
  ctx.fillStyle = '#555';
  const s = h / 2;
  for (let i = 0; i * s < w; i++)
    for (let j = 0; j < 2; j++) if ((i + j) % 2 === 0) ctx.fillRect(x + i * s, y + j * s, Math.min(s, w - i * s), s);
}

function drawDice(ctx: CanvasRenderingContext2D, x: number, y: number, s: number, zoom: number): void {
  ctx.beginPath();
  roundRect(ctx, x + 2, y + 2, s - 4, s - 4, 2);
  ctx.fillStyle = '#5a5a62';
  ctx.fill();
  ctx.fillStyle = '#eee';
  const r = Math.max(0.7, s * 0.07);
  for (const [dx, dy] of [
    [0.33, 0.33],
    [0.67, 0.67],
    [0.5, 0.5],
    [0.67, 0.33],
    [0.33, 0.67],
  ]) {
    ctx.beginPath();
    ctx.arc(x + s * dx, y + s * dy, r, 0, Math.PI * 2);
    ctx.fill();
  }
  void zoom;
}
