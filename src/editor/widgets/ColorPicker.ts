/**
 * An HSV colour picker (saturation/value square, hue strip, alpha, hex) editing an RGBA colour
 * as the graph stores it: sRGB-encoded, the values the 2D view shows (docs/materials.md), so
 * #808080 picked here is #808080 in the preview and in an exported base colour.
 */
import { hexToRgb, hsvToRgb, rgbToHex, rgbToHsv } from './colorSpace';

export class ColorPicker {
  readonly element: HTMLDivElement;
  private readonly sv: HTMLCanvasElement;
  private readonly hue: HTMLCanvasElement;
  private readonly alpha: HTMLInputElement;
  private readonly hex: HTMLInputElement;
  private h = 0;
  private s = 0;
  private v = 0;
  private a = 1;

  constructor(
    initial: readonly number[],
    private readonly onChange: (rgba: [number, number, number, number]) => void,
    withAlpha = true,
  ) {
    this.element = document.createElement('div');
    this.element.className = 'tg-colorpicker';
    this.element.innerHTML = `<canvas class="tg-cp-sv" width="180" height="120"></canvas><canvas class="tg-cp-hue" width="180" height="12"></canvas>
      <div class="tg-cp-row"><label>Hex <input class="tg-cp-hex" spellcheck="false" maxlength="7"></label>${withAlpha ? '<label>A <input class="tg-cp-alpha" type="range" min="0" max="1" step="0.01"></label>' : ''}</div>`;
    this.sv = this.element.querySelector('.tg-cp-sv')!;
    this.hue = this.element.querySelector('.tg-cp-hue')!;
    this.hex = this.element.querySelector('.tg-cp-hex')!;
    this.alpha = this.element.querySelector('.tg-cp-alpha') ?? document.createElement('input');
    this.set(initial);
    this.drag(this.sv, (x, y) => {
      this.s = x;
      this.v = 1 - y;
      this.changed();
    });
    this.drag(this.hue, (x) => {
      this.h = Math.min(0.9999, x);
      this.changed();
    });
    this.alpha.addEventListener('input', () => {
      this.a = Number(this.alpha.value);
      this.changed();
    });
    this.hex.addEventListener('change', () => {
      const rgb = hexToRgb(this.hex.value);
      if (!rgb) return;
      [this.h, this.s, this.v] = rgbToHsv(...rgb);
      this.changed();
    });
    this.hex.addEventListener('keydown', (e) => e.stopPropagation());
  }

  /** Shows an RGBA colour (sRGB-encoded, as the graph stores it). */
  set(rgba: readonly number[]): void {
    const rgb = [0, 1, 2].map((i) => Math.min(1, Math.max(0, rgba[i] ?? 0))) as [number, number, number];
    [this.h, this.s, this.v] = rgbToHsv(...rgb);
    this.a = rgba[3] ?? 1;
    this.paint();
  }

  private srgb(): [number, number, number] {
    return hsvToRgb(this.h, this.s, this.v);
  }

  private changed(): void {
    this.paint();
    const [r, g, b] = this.srgb();
    this.onChange([round(r), round(g), round(b), round(this.a)]);
  }

  private drag(el: HTMLCanvasElement, f: (x: number, y: number) => void): void {
    const at = (e: PointerEvent) => {
      const r = el.getBoundingClientRect();
      f(
        Math.min(1, Math.max(0, (e.clientX - r.left) / r.width)),
        Math.min(1, Math.max(0, (e.clientY - r.top) / r.height)),
      );
    };
    el.addEventListener('pointerdown', (e) => {
      el.setPointerCapture(e.pointerId);
      at(e);
    });
    el.addEventListener('pointermove', (e) => {
      if (el.hasPointerCapture(e.pointerId)) at(e);
    });
  }

  private paint(): void {
    const c = this.sv.getContext('2d')!;
    const { width: w, height: h } = this.sv;
    const [hr, hg, hb] = hsvToRgb(this.h, 1, 1);
    c.fillStyle = `rgb(${hr * 255}, ${hg * 255}, ${hb * 255})`;
    c.fillRect(0, 0, w, h);
    const white = c.createLinearGradient(0, 0, w, 0);
    white.addColorStop(0, '#fff');
    white.addColorStop(1, 'rgba(255,255,255,0)');
    c.fillStyle = white;
    c.fillRect(0, 0, w, h);
    const black = c.createLinearGradient(0, 0, 0, h);
    black.addColorStop(0, 'rgba(0,0,0,0)');
    black.addColorStop(1, '#000');
    c.fillStyle = black;
    c.fillRect(0, 0, w, h);
    c.strokeStyle = this.v > 0.5 ? '#000' : '#fff';
    c.lineWidth = 1.5;
    c.beginPath();
    c.arc(this.s * w, (1 - this.v) * h, 5, 0, Math.PI * 2);
    c.stroke();
    const hc = this.hue.getContext('2d')!;
    const g = hc.createLinearGradient(0, 0, this.hue.width, 0);
    for (let i = 0; i <= 6; i++) {
      const [r, gg, b] = hsvToRgb((i / 6) % 1, 1, 1);
      g.addColorStop(i / 6, `rgb(${r * 255}, ${gg * 255}, ${b * 255})`);
    }
    hc.fillStyle = g;
    hc.fillRect(0, 0, this.hue.width, this.hue.height);
    hc.fillStyle = '#fff';
    hc.fillRect(this.h * this.hue.width - 1.5, 0, 3, this.hue.height);
    this.hex.value = rgbToHex(this.srgb());
    this.alpha.value = String(this.a);
  }
}

function round(x: number): number {
  return Math.round(x * 10000) / 10000;
}
