/**
 * The colour-ramp editor: a gradient bar with its stops. Click the bar to add a stop,
 * drag a stop to move it, drag it off the bar (or press Delete) to remove it; the
 * selected stop's colour and position are edited below, with the interpolation.
 */
import type { RampInterpolation, RampStop, RampValue } from '../../graph/types';
import { fillRamp } from '../draw/drawWidgets';
import { colorToCss } from '../draw/canvasUtil';
import { ColorPicker } from './ColorPicker';

/** The colour of a ramp at t, interpolated as the shader does (for new stops). */
export function evalRamp(ramp: RampValue, t: number): [number, number, number, number] {
  const stops = [...ramp.stops].sort((a, b) => a.pos - b.pos);
  if (stops.length === 0) return [0, 0, 0, 1];
  if (t <= stops[0].pos) return [...stops[0].color];
  for (let i = 0; i + 1 < stops.length; i++) {
    const a = stops[i],
      b = stops[i + 1];
    if (t <= b.pos) {
      if (ramp.interpolation === 'constant') return [...a.color];
      let f = (t - a.pos) / Math.max(1e-6, b.pos - a.pos);
      if (ramp.interpolation === 'smooth') f = f * f * (3 - 2 * f);
      return [0, 1, 2, 3].map((k) => a.color[k] + (b.color[k] - a.color[k]) * f) as [number, number, number, number];
    }
  }
  return [...stops[stops.length - 1].color];
}

/** Ramps hold at most 16 stops (the shader's arrays). */
export const MAX_STOPS = 16;

export class RampEditor {
  readonly element: HTMLDivElement;
  private readonly bar: HTMLCanvasElement;
  private readonly stopsEl: HTMLDivElement;
  private readonly picker: ColorPicker;
  private readonly pos: HTMLInputElement;
  private readonly interp: HTMLSelectElement;
  private ramp: RampValue;
  private selected = 0;

  constructor(
    initial: RampValue,
    private readonly onChange: (ramp: RampValue) => void,
  ) {
    this.ramp = initial;
    this.element = document.createElement('div');
    this.element.className = 'tg-ramp-editor';
    this.element.innerHTML = `<div class="tg-ramp-bar-wrap"><canvas class="tg-ramp-bar" width="240" height="22"></canvas><div class="tg-ramp-stops"></div></div>
      <div class="tg-cp-row"><label>Position <input class="tg-ramp-pos" type="number" min="0" max="1" step="0.01"></label>
      <select class="tg-ramp-interp"><option value="linear">Linear</option><option value="smooth">Smooth</option><option value="constant">Constant</option></select>
      <button class="tg-ramp-del" title="Delete stop (Delete)">Delete</button></div>`;
    this.bar = this.element.querySelector('.tg-ramp-bar')!;
    this.stopsEl = this.element.querySelector('.tg-ramp-stops')!;
    this.pos = this.element.querySelector('.tg-ramp-pos')!;
    this.interp = this.element.querySelector('.tg-ramp-interp')!;
    this.picker = new ColorPicker(this.stop()?.color ?? [0, 0, 0, 1], (c) => this.update(this.selected, { color: c }));
    this.element.appendChild(this.picker.element);
    this.bar.addEventListener('pointerdown', (e) => this.addAt(e));
    this.pos.addEventListener('change', () => this.update(this.selected, { pos: clamp01(Number(this.pos.value)) }));
    this.pos.addEventListener('keydown', (e) => e.stopPropagation());
    this.interp.addEventListener('change', () =>
      this.commit({ ...this.ramp, interpolation: this.interp.value as RampInterpolation }),
    );
    this.element.querySelector('.tg-ramp-del')!.addEventListener('click', () => this.remove(this.selected));
    this.element.addEventListener('keydown', (e) => {
      if ((e.key === 'Delete' || e.key === 'x') && e.target === this.element) this.remove(this.selected);
    });
    this.element.tabIndex = -1;
    this.render();
  }

  private stop(): RampStop | undefined {
    return this.ramp.stops[this.selected];
  }

  private commit(ramp: RampValue): void {
    this.ramp = ramp;
    this.render();
    this.onChange(ramp);
  }

  private update(i: number, change: Partial<RampStop>): void {
    const stops = this.ramp.stops.map((s, k) => (k === i ? { ...s, ...change } : s));
    this.commit({ ...this.ramp, stops });
  }

  private remove(i: number): void {
    if (this.ramp.stops.length <= 1) return;
    const stops = this.ramp.stops.filter((_, k) => k !== i);
    this.selected = Math.max(0, Math.min(this.selected, stops.length - 1));
    this.commit({ ...this.ramp, stops });
    this.picker.set(this.stop()?.color ?? [0, 0, 0, 1]);
  }

  private addAt(e: PointerEvent): void {
    if (this.ramp.stops.length >= MAX_STOPS) return;
    const r = this.bar.getBoundingClientRect();
    const t = clamp01((e.clientX - r.left) / r.width);
    const stops = [...this.ramp.stops, { pos: round(t), color: evalRamp(this.ramp, t) }];
    this.selected = stops.length - 1;
    this.commit({ ...this.ramp, stops });
    this.picker.set(this.stop()!.color);
  }

  private render(): void {
    const c = this.bar.getContext('2d')!;
    c.clearRect(0, 0, this.bar.width, this.bar.height);
    fillRamp(c, this.ramp, 0, 0, this.bar.width, this.bar.height);
    this.stopsEl.replaceChildren(
      ...this.ramp.stops.map((s, i) => {
        const el = document.createElement('div');
        el.className = 'tg-ramp-stop' + (i === this.selected ? ' selected' : '');
        el.style.left = `${s.pos * 100}%`;
        el.style.setProperty('--stop', colorToCss([...s.color.slice(0, 3), 1]));
        el.title = `Stop at ${s.pos.toFixed(2)}: drag to move, drag down off the bar to delete`;
        el.addEventListener('pointerdown', (e) => this.dragStop(e, i));
        return el;
      }),
    );
    this.pos.value = String(this.stop()?.pos ?? 0);
    this.interp.value = this.ramp.interpolation;
  }

  private dragStop(e: PointerEvent, i: number): void {
    e.preventDefault();
    e.stopPropagation();
    this.selected = i;
    this.picker.set(this.stop()!.color);
    this.render();
    const el = this.stopsEl.children[i] as HTMLElement;
    el.setPointerCapture(e.pointerId);
    const r = this.bar.getBoundingClientRect();
    const move = (ev: PointerEvent) => {
      if (ev.clientY - r.bottom > 40 && this.ramp.stops.length > 1) return el.classList.add('removing');
      el.classList.remove('removing');
      this.update(i, { pos: round(clamp01((ev.clientX - r.left) / r.width)) });
      const moved = this.stopsEl.children[i] as HTMLElement | undefined;
      moved?.setPointerCapture(ev.pointerId);
    };
    const up = (ev: PointerEvent) => {
      window.removeEventListener('pointermove', move);
      window.removeEventListener('pointerup', up);
      if (ev.clientY - r.bottom > 40) this.remove(i);
    };
    window.addEventListener('pointermove', move);
    window.addEventListener('pointerup', up);
  }
}

function clamp01(x: number): number {
  return Number.isFinite(x) ? Math.min(1, Math.max(0, x)) : 0;
}

function round(x: number): number {
  return Math.round(x * 1000) / 1000;
}
