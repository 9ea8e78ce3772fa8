/**
 * DOM editors that open over a node's widget: typed entry for numbers (Enter commits,
 * Escape cancels), a colour picker, the colour-ramp editor and an enum menu. A popup
 * session is one undo step (a gesture), and Escape bails out of it.
 */
import type { ParamValue, RampValue, Scope } from '../../graph/types';
import type { EditorStore } from '../../session/EditorStore';
import type { Point, Rect } from '../geometry';
import type { WidgetLayout } from '../layout';
import { clampValue, componentOf, formatNumber, isInteger, withComponent } from '../widgetValues';
import { isRamp } from '../draw/drawWidgets';
import { ColorPicker } from './ColorPicker';
import { RampEditor } from './RampEditor';

/** Evaluates typed entry: a number, or simple arithmetic of numbers (+ - * / and parentheses). */
export function parseNumberEntry(text: string): number | null {
  const s = text.trim().replace(/,/g, '.');
  if (s === '') return null;
  if (!/^[-+*/().\d\seE]+$/.test(s)) return null;
  let i = 0;
  const peek = () => s[i];
  const skip = () => {
    while (s[i] === ' ') i++;
  };
  const num = (): number | null => {
    skip();
    if (peek() === '(') {
      i++;
      const v = expr();
      skip();
      if (peek() !== ')') return null;
      i++;
      return v;
    }
    if (peek() === '-' || peek() === '+') {
      const sign = s[i++] === '-' ? -1 : 1;
      const v = num();
      return v === null ? null : sign * v;
    }
    const m = /^\d*\.?\d+(?:[eE][-+]?\d+)?|^\d+\./.exec(s.slice(i));
    if (!m) return null;
    i += m[0].length;
    return Number(m[0]);
  };
  const term = (): number | null => {
    let v = num();
    for (;;) {
      skip();
      const op = peek();
      if (v === null || (op !== '*' && op !== '/')) return v;
      i++;
      const r = num();
      if (r === null) return null;
      v = op === '*' ? v * r : v / r;
    }
  };
  const expr = (): number | null => {
    let v = term();
    for (;;) {
      skip();
      const op = peek();
      if (v === null || (op !== '+' && op !== '-')) return v;
      i++;
      const r = term();
      if (r === null) return null;
      v = op === '+' ? v + r : v - r;
    }
  };
  const v = expr();
  skip();
  return v !== null && i === s.length && Number.isFinite(v) ? v : null;
}

export class WidgetPopups {
  private current: { element: HTMLElement; close: (commit: boolean) => void } | null = null;

  constructor(
    private readonly parent: HTMLElement,
    private readonly store: EditorStore,
    private readonly scope: () => Scope,
  ) {
    document.addEventListener('pointerdown', this.closeOutside, true);
  }

  private readonly closeOutside = (e: PointerEvent) => {
    if (this.current && !this.current.element.contains(e.target as Node)) this.close(true);
  };

  /** Closes any popup and removes the document listener (Editor.dispose). */
  dispose(): void {
    this.close(false);
    document.removeEventListener('pointerdown', this.closeOutside, true);
  }

  /** Whether a popup is showing (the editor's shortcuts stand back). */
  get isOpen(): boolean {
    return this.current !== null;
  }

  close(commit: boolean): void {
    const c = this.current;
    this.current = null;
    c?.close(commit);
    c?.element.remove();
  }

  private setParam(node: string, name: string, value: ParamValue): void {
    this.store.dispatch({
      ops: [{ kind: 'setParam', scope: this.scope(), node, name, value }],
      label: 'Change parameter',
    });
  }

  /** Opens the editor for a widget whose screen rectangle (relative to the editor) is `rect`. */
  open(node: string, w: WidgetLayout, rect: Rect, pointer: Point, component: number): void {
    this.close(true);
    switch (w.kind) {
      case 'slider':
      case 'number':
      case 'seed':
      case 'vector': {
        const n = Math.max(1, w.size);
        const sub =
          w.kind === 'vector' ? { x: rect.x + (rect.w / n) * component, y: rect.y, w: rect.w / n, h: rect.h } : rect;
        const value = componentOf(w.value, component);
        this.textEntry(
          sub,
          formatNumber(value, isInteger(w)),
          (text) => {
            const x = parseNumberEntry(text);
            if (x === null) return;
            this.setParam(node, w.param, withComponent(w.value, component, clampValue(x, w.spec, isInteger(w))));
          },
          { numeric: true },
        );
        return;
      }
      case 'color':
        return this.popup(rect, (el) => {
          const picker = new ColorPicker(
            Array.isArray(w.value) ? (w.value as number[]) : [0, 0, 0, 1],
            (c) => this.setParam(node, w.param, Array.isArray(w.value) && w.value.length === 3 ? c.slice(0, 3) : c),
            !(Array.isArray(w.value) && w.value.length === 3),
          );
          el.appendChild(picker.element);
        });
      case 'ramp':
        return this.popup(rect, (el) => {
          const ramp: RampValue = isRamp(w.value) ? w.value : { interpolation: 'linear', stops: [] };
          el.appendChild(new RampEditor(ramp, (r) => this.setParam(node, w.param, r)).element);
        });
      case 'enum':
        return this.menu(node, w, rect);
      default:
        void pointer;
    }
  }

  /** A gesture-wrapped popup: changes inside are one undo step; Escape reverts them. */
  private popup(anchor: Rect, fill: (el: HTMLDivElement) => void): void {
    const el = document.createElement('div');
    el.className = 'tg-popup';
    this.store.beginGesture();
    fill(el);
    this.parent.appendChild(el);
    this.place(el, anchor);
    el.tabIndex = -1;
    el.addEventListener('keydown', (e) => {
      if (e.key === 'Escape') {
        e.stopPropagation();
        this.close(false);
      } else if (e.key === 'Enter') this.close(true);
    });
    el.focus();
    this.current = { element: el, close: (commit) => (commit ? this.store.endGesture() : this.store.cancelGesture()) };
  }

  private place(el: HTMLElement, anchor: Rect): void {
    const pw = this.parent.clientWidth,
      ph = this.parent.clientHeight;
    const w = el.offsetWidth,
      h = el.offsetHeight;
    const x = Math.min(Math.max(6, anchor.x), pw - w - 6);
    const below = anchor.y + anchor.h + 4;
    const y = below + h < ph ? below : Math.max(6, anchor.y - h - 4);
    el.style.left = `${x}px`;
    el.style.top = `${y}px`;
  }

  private menu(node: string, w: WidgetLayout, anchor: Rect): void {
    const el = document.createElement('div');
    el.className = 'tg-popup tg-menu';
    const options = w.setting
      ? w.setting.options.map((o) => ({ value: o.value as string | number, label: o.label }))
      : (w.spec.options ?? []).map((o) => ({ value: o.value as string | number, label: o.label }));
    for (const o of options) {
      const item = document.createElement('div');
      item.className = 'tg-menu-item' + (String(o.value) === String(w.value) ? ' selected' : '');
      item.textContent = o.label;
      item.addEventListener('click', () => {
        this.close(true);
        if (w.target === 'setting')
          this.store.dispatch({
            ops: [{ kind: 'setSetting', scope: this.scope(), node, name: w.param, value: String(o.value) }],
            label: 'Change setting',
          });
        else this.setParam(node, w.param, o.value);
      });
      el.appendChild(item);
    }
    this.parent.appendChild(el);
    el.style.minWidth = `${Math.max(120, anchor.w)}px`;
    this.place(el, anchor);
    el.tabIndex = -1;
    el.addEventListener('keydown', (e) => e.key === 'Escape' && this.close(false));
    el.focus();
    this.current = { element: el, close: () => {} };
  }

  /**
   * An input over `rect`; Enter or leaving commits, Escape cancels. With `onTab`, Tab
   * commits and then runs it (a group's name: Tab goes on into the group).
   */
  textEntry(
    rect: Rect,
    initial: string,
    commit: (text: string) => void,
    { numeric = false, onTab }: { numeric?: boolean; onTab?: () => void } = {},
  ): void {
    this.close(true);
    const input = document.createElement('input');
    input.className = 'tg-text-entry' + (numeric ? ' numeric' : '');
    input.value = initial;
    input.spellcheck = false;
    Object.assign(input.style, {
      left: `${rect.x}px`,
      top: `${rect.y}px`,
      width: `${rect.w}px`,
      height: `${rect.h}px`,
      fontSize: `${Math.max(11, Math.min(16, rect.h * 0.55))}px`,
    });
    this.parent.appendChild(input);
    let done = false;
    const finish = (ok: boolean) => {
      if (done) return;
      done = true;
      if (ok && input.value !== initial) commit(input.value);
      if (this.current?.element === input) this.current = null;
      input.remove();
    };
    input.addEventListener('keydown', (e) => {
      e.stopPropagation();
      if (e.key === 'Enter') finish(true);
      else if (e.key === 'Escape') finish(false);
      else if (e.key === 'Tab' && onTab) {
        e.preventDefault();
        finish(true);
        onTab();
      }
    });
    input.addEventListener('blur', () => finish(true));
    this.current = { element: input, close: (ok) => finish(ok) };
    input.focus();
    input.select();
  }
}
