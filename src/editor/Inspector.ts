/**
 * The inspector panel: the active node's label and colour (critique 6.1.1), what it is,
 * its preview mode, every parameter as a DOM control, and its errors. Edits go through
 * the editor's store; a slider drag or a colour pick is one undo step.
 */
import type { ParamValue, RampValue } from '../graph/types';
import { nodeDefinition } from '../nodes/library';
import type { Editor } from './Editor';
import type { WidgetLayout } from './layout';
import { isRamp } from './draw/drawWidgets';
import { colorToCss } from './draw/canvasUtil';
import { categoryColor, nodeCategory, typeTitle } from './nodeStyle';
import { ColorPicker } from './widgets/ColorPicker';
import { RampEditor } from './widgets/RampEditor';
import { parseNumberEntry } from './widgets/WidgetPopups';
import {
  clampValue,
  componentOf,
  formatNumber,
  implicitName,
  isInteger,
  sliderRange,
  withComponent,
} from './widgetValues';
import { groupSection, promoteButton } from './GroupInspector';
import { meshSection } from './MeshInspector';
import type { SavedNodesHost } from './scopes/savedNode';
import { button, el, heading, input, row } from './inspectorDom';
import { graphAtPath, pathTitles, ROOT_PATH, samePath, type ScopePath } from './scopes/scopePath';

export class Inspector {
  readonly element: HTMLDivElement;
  private nodeId: string | null = null;
  private path: ScopePath = ROOT_PATH;
  private renderedFor: unknown = null;
  private renderedGroups: unknown = null;
  private openPicker: string | null = null;

  /** My nodes, when the app has them (saving groups as reusable nodes); the editor's, so its context menu saves there too. */
  get saved(): SavedNodesHost | null {
    return this.editor.savedNodes;
  }

  set saved(host: SavedNodesHost | null) {
    this.editor.savedNodes = host;
  }

  constructor(
    parent: HTMLElement,
    private readonly editor: Editor,
  ) {
    this.element = document.createElement('div');
    this.element.className = 'tg-inspector';
    parent.appendChild(this.element);
    editor.session.onChange(() => this.refresh());
    this.refresh();
  }

  /** Shows a node of the graph at `path` (null: the empty state). */
  show(id: string | null, path: ScopePath = ROOT_PATH): void {
    if (id !== this.nodeId || !samePath(path, this.path)) this.openPicker = null;
    this.nodeId = id;
    this.path = path;
    this.renderedFor = null;
    this.refresh();
  }

  /** Renders again (My nodes changed). */
  update(): void {
    this.renderedFor = null;
    this.refresh();
  }

  private refresh(): void {
    const node = this.nodeId
      ? graphAtPath(this.editor.doc, this.path)?.nodes.find((n) => n.id === this.nodeId)
      : undefined;
    // keep controls (and focus) while the user drags one of them: only re-render on real change
    // (a group node also shows its definition, which changes without the node changing)
    if (node === this.renderedFor && node !== undefined && this.renderedGroups === this.editor.doc.groups) return;
    this.renderedGroups = this.editor.doc.groups;
    if (
      this.element.contains(document.activeElement) &&
      node &&
      this.renderedFor &&
      (this.renderedFor as { id: string }).id === node.id &&
      this.editor.store.inGesture
    ) {
      this.renderedFor = node;
      return;
    }
    this.renderedFor = node ?? null;
    this.element.replaceChildren();
    if (!node) {
      this.element.innerHTML = `<div class="tg-insp-empty"><p>Select a node to see its parameters.</p><p class="dim">Shift A or Space adds a node; zoom in on a node to read its GLSL.</p></div>`;
      const mesh = this.editor.doc.mesh;
      if (mesh) this.element.appendChild(meshSection(this.editor, mesh));
      return;
    }
    const path = this.path;
    const layout = this.editor.layoutsAt(path).get(node.id);
    const def = nodeDefinition(node.type);
    const head = el('div', 'tg-insp-head');
    const chip = el('span', 'tg-insp-chip');
    chip.style.background = node.color ?? categoryColor(nodeCategory(node));
    const title = el('div', 'tg-insp-title');
    title.textContent = typeTitle(this.editor.doc, node);
    const idEl = el('span', 'tg-insp-id');
    idEl.textContent = node.id;
    head.append(chip, title, idEl);
    this.element.appendChild(head);
    if (path.length) {
      const where = el('p', 'tg-insp-where');
      where.textContent = `Inside ${pathTitles(this.editor.doc, path).slice(1).join(' › ')}`;
      this.element.appendChild(where);
    }
    if (def?.description || node.type === 'code') {
      const d = el('p', 'tg-insp-desc');
      d.textContent = def?.description ?? 'Your own GLSL function. Zoom in on the node to edit it.';
      this.element.appendChild(d);
    }
    const sec = this.section('Node');
    const label = input('text', node.label ?? '');
    label.placeholder = typeTitle(this.editor.doc, node);
    label.setAttribute('aria-label', 'Label');
    label.addEventListener('change', () => this.editor.edits.relabel(node.id, label.value, path));
    sec.appendChild(row('Label', label));
    const color = input('color', node.color ?? categoryColor(nodeCategory(node)));
    color.setAttribute('aria-label', 'Colour');
    color.addEventListener('change', () => this.editor.edits.recolour(node.id, color.value, path));
    const reset = button('Reset', () => this.editor.edits.recolour(node.id, undefined, path));
    reset.disabled = node.color === undefined;
    reset.title = 'Back to the category colour';
    sec.appendChild(row('Colour', color, reset));
    const mode = document.createElement('select');
    for (const [v, t] of [
      ['slice', '2D slice'],
      ['raw', '2D slice, raw values'],
      ['sphere', 'Sphere'],
      ['plot', 'Plot'],
      ['off', 'Off'],
    ])
      mode.add(new Option(t, v, undefined, (node.preview ?? 'slice') === v));
    mode.addEventListener('change', () => this.editor.edits.setPreviewMode(node.id, mode.value as 'slice', path));
    sec.appendChild(row('Preview', mode));
    const group = groupSection(this.editor, node, path, this.saved);
    if (group) this.element.appendChild(group);
    const widgets = (layout?.widgets ?? []).filter((w) => w.kind !== 'label');
    if (widgets.length) {
      const ps = this.section('Parameters');
      for (const w of widgets) {
        const control = this.control(node.id, w);
        const promote = w.target === 'param' ? promoteButton(this.editor, node, w.param, path) : null;
        if (promote) control.querySelector('.tg-insp-control')?.appendChild(promote);
        ps.appendChild(control);
      }
    }
    const connected = (layout?.widgets ?? []).filter((w) => w.kind === 'label');
    if (connected.length) {
      const cs = this.section('Connected inputs');
      for (const w of connected) {
        const e = this.editor.graphAt(path).edges.find((x) => x.to.node === node.id && x.to.port === w.param);
        const t = el('span', 'dim');
        t.textContent = e ? `from ${e.from.node}.${e.from.port}` : '';
        cs.appendChild(row(w.label, t));
      }
    }
    const errors = this.editor.errorsOf(node.id, path);
    if (errors.length) {
      const es = this.section('Problems');
      for (const d of errors) {
        const p = el('p', 'tg-insp-error');
        p.textContent = (d.line !== undefined ? `line ${d.line}: ` : '') + d.message;
        es.appendChild(p);
      }
    }
  }

  private section(title: string): HTMLDivElement {
    const s = el('div', 'tg-insp-section');
    s.appendChild(heading(title));
    this.element.appendChild(s);
    return s;
  }

  private setParam(node: string, name: string, value: ParamValue): void {
    this.editor.edits.setParam(node, name, value, this.path);
  }

  /** A DOM control for one widget. */
  private control(node: string, w: WidgetLayout): HTMLElement {
    const integer = isInteger(w);
    switch (w.kind) {
      case 'slider':
      case 'number':
      case 'seed': {
        const wrap = el('div', 'tg-insp-slider');
        const v = componentOf(w.value, 0);
        const num = input('text', formatNumber(v, integer));
        num.className = 'tg-num';
        num.addEventListener('change', () => {
          const x = parseNumberEntry(num.value);
          if (x !== null) this.setParam(node, w.param, withComponent(w.value, 0, clampValue(x, w.spec, integer)));
        });
        if (w.kind === 'slider') {
          const [lo, hi] = sliderRange(w.spec);
          const range = input('range', String(v));
          range.min = String(lo);
          range.max = String(hi);
          range.step = String(w.spec.step ?? (integer ? 1 : (hi - lo) / 1000));
          this.gestureOn(range);
          range.addEventListener('input', () =>
            this.setParam(node, w.param, withComponent(w.value, 0, clampValue(Number(range.value), w.spec, integer))),
          );
          wrap.append(range, num);
        } else wrap.append(num);
        if (w.kind === 'seed')
          wrap.append(
            button('🎲', () => this.setParam(node, w.param, Math.floor(Math.random() * 100000)), 'Random seed'),
          );
        return row(w.label, wrap);
      }
      case 'vector': {
        const implicit = implicitName(w.spec);
        if (implicit) {
          // unconnected, the node reads the shader's coordinate here; the stored value is unused
          const used = el('span', 'tg-insp-implicit');
          used.textContent = `${implicit} (while unconnected)`;
          return row(w.label, used);
        }
        const wrap = el('div', 'tg-insp-vector');
        for (let i = 0; i < w.size; i++) {
          const num = input('text', formatNumber(componentOf(w.value, i)));
          num.className = 'tg-num';
          num.title = 'XYZW'[i] ?? '';
          num.addEventListener('change', () => {
            const x = parseNumberEntry(num.value);
            if (x !== null) this.setParam(node, w.param, withComponent(w.value, i, clampValue(x, w.spec, false)));
          });
          wrap.appendChild(num);
        }
        return row(w.label, wrap);
      }
      case 'color': {
        const wrap = el('div', 'tg-insp-colorwrap');
        const swatch = el('button', 'tg-swatch');
        const value = Array.isArray(w.value) ? (w.value as number[]) : [0, 0, 0, 1];
        swatch.style.background = colorToCss(value);
        swatch.setAttribute('aria-label', `${w.label} colour`);
        const key = `${node}:${w.param}`;
        swatch.addEventListener('click', () => {
          this.openPicker = this.openPicker === key ? null : key;
          this.renderedFor = null;
          this.refresh();
        });
        wrap.appendChild(swatch);
        const r = row(w.label, wrap);
        if (this.openPicker === key) {
          const picker = new ColorPicker(
            value,
            (c) => this.setParam(node, w.param, value.length === 3 ? c.slice(0, 3) : c),
            value.length !== 3,
          );
          this.gestureOn(picker.element);
          const box = el('div', 'tg-insp-picker');
          box.appendChild(picker.element);
          const outer = el('div');
          outer.append(r, box);
          return outer;
        }
        return r;
      }
      case 'ramp': {
        const ramp: RampValue = isRamp(w.value) ? w.value : { interpolation: 'linear', stops: [] };
        const editor = new RampEditor(ramp, (next) => this.setParam(node, w.param, next));
        this.gestureOn(editor.element);
        const outer = el('div', 'tg-insp-ramp');
        const h = el('div', 'tg-insp-label');
        h.textContent = w.label;
        outer.append(h, editor.element);
        return outer;
      }
      case 'enum': {
        const sel = document.createElement('select');
        const options = w.setting
          ? w.setting.options.map((o) => [o.value, o.label])
          : (w.spec.options ?? []).map((o) => [String(o.value), o.label]);
        for (const [v, t] of options) sel.add(new Option(t, v, undefined, v === String(w.value)));
        sel.addEventListener('change', () => {
          if (w.target === 'setting')
            this.editor.store.dispatch({
              ops: [
                { kind: 'setSetting', scope: this.editor.scopeOf(this.path), node, name: w.param, value: sel.value },
              ],
              label: 'Change setting',
            });
          else this.setParam(node, w.param, Number(sel.value));
        });
        return row(w.label, sel);
      }
      case 'toggle': {
        const cb = input('checkbox', '');
        cb.checked = w.value === true || w.value === 1;
        cb.addEventListener('change', () => this.setParam(node, w.param, cb.checked));
        return row(w.label, cb);
      }
      default:
        return row(w.label, el('span'));
    }
  }

  /** Pointer-down to pointer-up on `target` is one undo step. */
  private gestureOn(target: HTMLElement): void {
    target.addEventListener('pointerdown', () => {
      this.editor.store.beginGesture();
      const up = () => {
        window.removeEventListener('pointerup', up);
        this.editor.store.endGesture();
        this.renderedFor = null;
        this.refresh();
      };
      window.addEventListener('pointerup', up);
    });
  }
}
