/**
 * In-place code editing (the design document, 5.2: zoom into a node to see and edit its
 * GLSL). When a node's code is big enough on screen, a CodeMirror 6 view is laid exactly
 * over the code box the canvas drew, same font, same colours, so the hand-over does not
 * show. Code nodes are editable; library nodes are read-only with an "Edit as code"
 * button. Compile errors are underlined at their line.
 */
import { EditorState, type Extension } from '@codemirror/state';
import { EditorView, keymap } from '@codemirror/view';
import { defaultKeymap, indentWithTab } from '@codemirror/commands';
import { HighlightStyle, syntaxHighlighting, bracketMatching } from '@codemirror/language';
import { setDiagnostics, type Diagnostic as CmDiagnostic } from '@codemirror/lint';
import { tags as t } from '@lezer/highlight';
import type { Diagnostic } from '../graph/diagnostic';
import type { NodeInstance } from '../graph/types';
import type { Camera } from './camera';
import { intersects } from './geometry';
import { glslLanguage } from './glslLanguage';
import { CODE_LINE, type NodeLayout } from './layout';
import { codeEditable } from './semanticZoom';
import { CODE_COLORS, FONT_MONO } from './theme';

/** What the overlay asks of the editor; `path` is the group instance path of the graph the node is in. */
export interface CodeOverlayHost {
  /** Commits a code node's new text (one transaction); false when refused. */
  setCode(path: readonly string[], node: string, code: string): boolean;
  /** The "Edit as code" button of a library node. */
  convert(path: readonly string[], node: string): void;
  /** The node at a path now (sync follows undo and edits made elsewhere). */
  nodeAt(path: readonly string[], node: string): NodeInstance | undefined;
  undo(): void;
  redo(): void;
  /** Forwards a wheel event to the canvas, so zooming works over the code too. */
  wheel(e: WheelEvent): void;
}

const MAX_MOUNTED = 4;
/**
 * A pause in typing this long commits the text (one transaction, one recompile). Short enough
 * that the node's preview follows a keystroke within half a second; each text is read once
 * (the compiler caches by content), so a commit of a large node costs its compile only.
 */
const COMMIT_MS = 150;

const highlight = HighlightStyle.define([
  { tag: t.keyword, color: CODE_COLORS.keyword },
  { tag: [t.typeName], color: CODE_COLORS.type },
  { tag: [t.standard(t.variableName)], color: CODE_COLORS.builtin },
  { tag: [t.number, t.atom, t.bool], color: CODE_COLORS.number },
  { tag: t.comment, color: CODE_COLORS.comment, fontStyle: 'normal' },
  { tag: t.operator, color: CODE_COLORS.operator },
  { tag: t.meta, color: CODE_COLORS.preprocessor },
  { tag: t.definition(t.variableName), color: CODE_COLORS.function },
]);

const theme = EditorView.theme(
  {
    '&': { backgroundColor: 'transparent', color: CODE_COLORS.plain, height: '100%' },
    '.cm-scroller': { fontFamily: FONT_MONO, lineHeight: String(CODE_LINE), overflow: 'hidden' },
    '.cm-content': { padding: '0', caretColor: '#fff' },
    '.cm-line': { padding: '0' },
    '&.cm-focused': { outline: 'none' },
    '.cm-cursor': { borderLeftColor: '#fff' },
    '.cm-selectionBackground, &.cm-focused .cm-selectionBackground, ::selection': {
      backgroundColor: 'rgba(90, 130, 220, 0.45) !important',
    },
    '.cm-lintRange-error': {
      backgroundImage: 'none',
      textDecoration: 'underline wavy #e5484d',
      textUnderlineOffset: '0.2em',
    },
    '.cm-tooltip': { fontFamily: 'system-ui, sans-serif', fontSize: '12px' },
  },
  { dark: true },
);

/** A node drawn in the last frame: its key (graph/nodeKey.ts), graph path, layout and screen transform. */
export interface CodeCandidate {
  readonly key: string;
  readonly path: readonly string[];
  readonly layout: NodeLayout;
  /** screen = world * zoom + (x, y) for the node's graph. */
  readonly transform: { readonly zoom: number; readonly x: number; readonly y: number };
}

/** The errors of a node of the graph at `path`. */
type ErrorsOf = (path: readonly string[], node: string) => readonly Diagnostic[];

interface Mounted {
  readonly key: string;
  readonly path: readonly string[];
  readonly node: string;
  view: EditorView;
  readonly element: HTMLDivElement;
  readonly editable: boolean;
  pending: ReturnType<typeof setTimeout> | null;
  diagnosticsKey: string;
}

export class CodeOverlay {
  private readonly layer: HTMLDivElement;
  private readonly mounted = new Map<string, Mounted>();
  private errorsOf: ErrorsOf = () => [];

  constructor(
    parent: HTMLElement,
    private readonly host: CodeOverlayHost,
  ) {
    this.layer = document.createElement('div');
    this.layer.className = 'tg-code-layer';
    parent.appendChild(this.layer);
  }

  /** Commits pending edits and destroys every CodeMirror view (Editor.dispose). */
  dispose(): void {
    for (const id of [...this.mounted.keys()]) this.unmount(id);
    this.layer.remove();
  }

  /** How many CodeMirror views are mounted (a change means the canvas must draw the code boxes again). */
  get mountedCount(): number {
    return this.mounted.size;
  }

  /** Whether CodeMirror currently shows this node's code (key: nodeKey). */
  isMounted(key: string): boolean {
    return this.mounted.has(key);
  }

  /** The mounted editor of a node (key: nodeKey; tests type into it). */
  viewOf(key: string): EditorView | null {
    return this.mounted.get(key)?.view ?? null;
  }

  /** After each frame: mounts editors on code big enough to edit, positions them, unmounts the rest. */
  update(cam: Camera, shown: readonly CodeCandidate[], errorsOf: ErrorsOf): void {
    this.errorsOf = errorsOf;
    const screen = { x: 0, y: 0, w: cam.width, h: cam.height };
    const centre = { x: cam.width / 2, y: cam.height / 2 };
    const wanted = shown
      .filter(
        (c) => c.layout.code && codeEditable(c.layout.code.font, c.transform.zoom) && intersects(screenRect(c), screen),
      )
      .sort((a, b) => dist(a, centre) - dist(b, centre))
      .slice(0, MAX_MOUNTED);
    const keep = new Set(wanted.map((c) => c.key));
    const drawn = new Map(shown.map((c) => [c.key, c]));
    for (const [key, m] of this.mounted) {
      // never pull an editor from under the user's cursor while they type
      if (!keep.has(key) && !(m.view.hasFocus && drawn.has(key))) this.unmount(key);
    }
    for (const c of wanted) {
      const m = this.mounted.get(c.key) ?? this.mount(c);
      this.place(m, c);
    }
    for (const [key, m] of this.mounted) {
      const c = drawn.get(key);
      if (c && !keep.has(key)) this.place(m, c);
    }
  }

  private place(m: Mounted, c: CodeCandidate): void {
    const code = c.layout.code!;
    const z = c.transform.zoom;
    const r = screenRect(c);
    const s = m.element.style;
    s.transform = `translate(${r.x}px, ${r.y}px)`;
    s.width = `${r.w}px`;
    s.height = `${r.h}px`;
    s.padding = `${4 * z}px`;
    const fontPx = `${code.font * z}px`;
    if (s.fontSize !== fontPx) {
      s.fontSize = fontPx;
      m.view.requestMeasure();
    }
  }

  private mount(c: CodeCandidate): Mounted {
    const l = c.layout;
    const id = l.node.id;
    const code = l.code!;
    const element = document.createElement('div');
    element.className = 'tg-code' + (code.editable ? ' editable' : ' readonly');
    element.dataset.node = id;
    if (c.path.length) element.dataset.path = c.path.join('/');
    this.layer.appendChild(element);
    const m: Mounted = {
      key: c.key,
      path: c.path,
      node: id,
      view: null as unknown as EditorView,
      element,
      editable: code.editable,
      pending: null,
      diagnosticsKey: '',
    };
    const extensions: Extension[] = [
      glslLanguage,
      syntaxHighlighting(highlight),
      bracketMatching(),
      theme,
      keymap.of([
        { key: 'Mod-z', run: () => (this.flushOne(m), this.host.undo(), true) },
        { key: 'Mod-Shift-z', run: () => (this.flushOne(m), this.host.redo(), true) },
        { key: 'Mod-y', run: () => (this.flushOne(m), this.host.redo(), true) },
        { key: 'Escape', run: (v) => (v.contentDOM.blur(), true) },
        indentWithTab,
        ...defaultKeymap,
      ]),
      EditorState.tabSize.of(4),
    ];
    if (code.editable) {
      extensions.push(
        EditorView.updateListener.of((u) => {
          if (!u.docChanged) return;
          if (m.pending) clearTimeout(m.pending);
          m.pending = setTimeout(() => this.flushOne(m), COMMIT_MS);
        }),
        EditorView.domEventHandlers({ blur: () => void this.flushOne(m) }),
      );
    } else extensions.push(EditorState.readOnly.of(true), EditorView.editable.of(false));
    m.view = new EditorView({ parent: element, state: EditorState.create({ doc: code.text, extensions }) });
    if (!code.editable) {
      const button = document.createElement('button');
      button.className = 'tg-code-convert';
      button.textContent = 'Edit as code';
      button.title = 'Turn this library node into a code node you can edit';
      button.addEventListener('click', () => this.host.convert(c.path, id));
      element.appendChild(button);
    }
    element.addEventListener(
      'wheel',
      (e) => {
        e.preventDefault();
        this.host.wheel(e);
      },
      { passive: false },
    );
    this.mounted.set(c.key, m);
    this.applyDiagnostics(m);
    return m;
  }

  private unmount(id: string): void {
    const m = this.mounted.get(id);
    if (!m) return;
    this.flushOne(m);
    m.view.destroy();
    m.element.remove();
    this.mounted.delete(id);
  }

  private flushOne(m: Mounted): void {
    if (!m.pending) return;
    clearTimeout(m.pending);
    m.pending = null;
    this.host.setCode(m.path, m.node, m.view.state.doc.toString());
  }

  /** Commits every pending edit now (before undo, save, export). */
  flush(): void {
    for (const m of this.mounted.values()) this.flushOne(m);
  }

  /** Follows document changes made elsewhere (undo, redo, another widget). */
  sync(): void {
    for (const [id, m] of this.mounted) {
      const node = this.host.nodeAt(m.path, m.node);
      if (!node) {
        this.unmount(id);
        continue;
      }
      if (m.editable !== (node.type === 'code')) {
        this.unmount(id);
        continue;
      }
      if (m.editable && !m.pending) {
        const text = node.code ?? '';
        const cur = m.view.state.doc.toString();
        if (text !== cur) m.view.dispatch({ changes: { from: 0, to: cur.length, insert: text } });
      }
    }
  }

  /** Underlines errors at their line in every mounted editor. */
  setDiagnostics(errorsOf: ErrorsOf): void {
    this.errorsOf = errorsOf;
    for (const m of this.mounted.values()) this.applyDiagnostics(m);
  }

  private applyDiagnostics(m: Mounted): void {
    const doc = m.view.state.doc;
    const list: CmDiagnostic[] = this.errorsOf(m.path, m.node)
      .filter((d) => d.line !== undefined && d.line >= 1 && d.line <= doc.lines)
      .map((d) => {
        const line = doc.line(d.line!);
        const start = line.from + (line.text.length - line.text.trimStart().length);
        return { from: start, to: Math.max(start + 1, line.to), severity: d.severity, message: d.message };
      });
    const key = JSON.stringify(list);
    if (key === m.diagnosticsKey) return;
    m.diagnosticsKey = key;
    m.element.classList.toggle('has-error', list.length > 0);
    m.view.dispatch(setDiagnostics(m.view.state, list));
  }
}

/** A candidate's code box on screen. */
function screenRect(c: CodeCandidate): { x: number; y: number; w: number; h: number } {
  const r = c.layout.code!.rect;
  const t = c.transform;
  return { x: r.x * t.zoom + t.x, y: r.y * t.zoom + t.y, w: r.w * t.zoom, h: r.h * t.zoom };
}

function dist(c: CodeCandidate, p: { x: number; y: number }): number {
  const r = screenRect(c);
  return Math.hypot(r.x + r.w / 2 - p.x, r.y + r.h / 2 - p.y);
}
