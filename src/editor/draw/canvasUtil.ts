/** Canvas 2D helpers: rounded rectangles, colour arithmetic, text fitting. */

/** Adds a rounded rectangle path (per-corner radii: tl, tr, br, bl). */
export function roundRect(
  ctx: CanvasRenderingContext2D,
  x: number,
  y: number,
  w: number,
  h: number,
  r: number | [number, number, number, number],
): void {
  const [tl, tr, br, bl] = typeof r === 'number' ? [r, r, r, r] : r;
  ctx.moveTo(x + tl, y);
  ctx.lineTo(x + w - tr, y);
  ctx.arcTo(x + w, y, x + w, y + tr, tr);
  ctx.lineTo(x + w, y + h - br);
  ctx.arcTo(x + w, y + h, x + w - br, y + h, br);
  ctx.lineTo(x + bl, y + h);
  ctx.arcTo(x, y + h, x, y + h - bl, bl);
  ctx.lineTo(x, y + tl);
  ctx.arcTo(x, y, x + tl, y, tl);
  ctx.closePath();
}

/** Parses "#rrggbb" into [r, g, b] in 0..255 (grey for anything else). */
export function parseHex(hex: string): [number, number, number] {
  const m = /^#?([0-9a-f]{6})$/i.exec(hex);
  if (!m) return [128, 128, 128];
  const n = Number.parseInt(m[1], 16);
  return [(n >> 16) & 255, (n >> 8) & 255, n & 255];
}

/** Mixes a colour towards black (t < 0) or white (t > 0). */
export function shade(hex: string, t: number): string {
  const [r, g, b] = parseHex(hex);
  const f = (c: number) => Math.round(t < 0 ? c * (1 + t) : c + (255 - c) * t);
  return `rgb(${f(r)}, ${f(g)}, ${f(b)})`;
}

/** A graph colour as CSS: graph colours are sRGB-encoded already (docs/materials.md), so a swatch shows what the preview shows. */
export function colorToCss(c: readonly number[]): string {
  const enc = (x: number) => Math.round(255 * Math.min(1, Math.max(0, x)));
  return `rgba(${enc(c[0] ?? 0)}, ${enc(c[1] ?? 0)}, ${enc(c[2] ?? 0)}, ${Math.min(1, Math.max(0, c[3] ?? 1))})`;
}

const fitCache = new Map<string, string>();

/** `text` shortened with an ellipsis to fit `maxWidth` in the current font (cached per font). */
export function fitText(ctx: CanvasRenderingContext2D, text: string, maxWidth: number): string {
  const key = `${ctx.font}|${maxWidth.toFixed(1)}|${text}`;
  const hit = fitCache.get(key);
  if (hit !== undefined) return hit;
  let out = text;
  if (ctx.measureText(text).width > maxWidth) {
    let lo = 0,
      hi = text.length;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (ctx.measureText(text.slice(0, mid) + '…').width <= maxWidth) lo = mid;
      else hi = mid - 1;
    }
    out = lo > 0 ? text.slice(0, lo) + '…' : '';
  }
  if (fitCache.size > 4000) fitCache.clear();
  fitCache.set(key, out);
  return out;
}
