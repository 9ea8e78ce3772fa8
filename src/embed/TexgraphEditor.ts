/**
 * createEditor(): the texgraph editor inside any element of a page: the node graph with
 * its previews, and (optionally) the main 3D preview and the inspector beside it, sized
 * to the element. It is the app's Workspace (app/Workspace.ts: one DocumentSession, the
 * Editor, the inspector and the main preview), and its methods go through the same editor
 * operations the app's menus and keys use, so every change is one undo step.
 *
 * Editors on one page share nothing but the stylesheet: each has its own document, undo
 * history, WebGL2 context and listeners, and destroy() releases all of them.
 */
import { ROOT } from '../graph/scopeGraph';
import type { CompileResult } from '../compiler/types';
import type { Diagnostic } from '../graph/diagnostic';
import { newId } from '../graph/newId';
import type { Operation } from '../graph/operation';
import type { GraphDocument, NodeInstance, ParamValue, PortRef } from '../graph/types';
import { CODE_TYPE } from '../graph/types';
import { resolvePorts } from '../compiler/resolvePorts';
import { checkParamValue } from '../graph/checkParamValue';
import { nodeDefinition } from '../nodes/library';
import type { Editor } from '../editor/Editor';
import type { ChangeOrigin } from '../session/EditorStore';
import type { DocumentSession } from '../session/DocumentSession';
import { Workspace, WORKSPACE_HTML } from '../app/Workspace';
import { commandById } from '../editor/commands/command';
import { EDITOR_COMMANDS } from '../editor/commands/editorCommands';
import { DEFAULT_CODE } from '../editor/paletteEntries';
import type { MainShape } from '../render/preview/MainPreview';
import { defaultGraph } from '../app/defaultGraph';
import { readDocument } from '../app/readDocument';
import { renderPng } from '../app/renderPng';
import { EMBED_CLASS, useEditorStyles } from './editorStyles';
import type { LoadResult } from './Renderer';

/** Which panels show beside the graph. */
export interface EditorPanels {
  /** The main preview (sphere, cube, cylinder, plane, 2D); default true. */
  readonly preview?: boolean;
  /** The inspector of the selected node; default true. */
  readonly inspector?: boolean;
}

/** Theme colours of the panels and menus, as CSS colours (the graph canvas keeps its dark theme). */
export interface EditorTheme {
  readonly accent?: string;
  readonly background?: string;
  readonly panel?: string;
  readonly text?: string;
  readonly font?: string;
}

/** Options of createEditor. */
export interface EditorOptions {
  /** The graph to open (a document or its JSON text); the marble texture when absent. */
  readonly graph?: GraphDocument | string;
  /** View and inspect only: every change the user or a method tries is refused. */
  readonly readOnly?: boolean;
  readonly panels?: EditorPanels;
  readonly theme?: EditorTheme;
  /** The shape the main preview starts with; 'sphere' by default. */
  readonly shape?: MainShape;
}

/** What each event passes to its listeners. */
export interface EditorEvents {
  /** The document changed (an edit, undo, redo or setGraph). */
  readonly change: { readonly graph: GraphDocument; readonly origin: ChangeOrigin };
  /** The shader source changed (not for parameter changes: those only change uniforms). */
  readonly compile: CompileResult;
  /** The graph's errors changed; an empty list means they are all fixed. */
  readonly error: readonly Diagnostic[];
  /** The selection changed. */
  readonly selection: {
    readonly nodes: readonly string[];
    readonly active: string | null;
    readonly path: readonly string[];
  };
}

/** The name of an editor event. */
export type EditorEventName = keyof EditorEvents;

/** What a change method did: ok, or why nothing changed. */
export type EditResult = { readonly ok: true } | { readonly ok: false; readonly message: string };

/** Options of addNode. */
export interface AddNodeOptions {
  /** Node id; a fresh one from the type's name when absent. */
  readonly id?: string;
  /** Canvas position of the node's top-left corner; the middle of the view when absent. */
  readonly position?: readonly [number, number];
  readonly params?: Readonly<Record<string, ParamValue>>;
  readonly label?: string;
  /** GLSL of a code node (type "code"); a small example function when absent. */
  readonly code?: string;
}

/** Options of exportPNG. */
export interface ExportPngOptions {
  readonly width: number;
  readonly height: number;
  /** tg_time in seconds; the main preview's time when absent. */
  readonly time?: number;
}

type Listeners = { [K in EditorEventName]: Set<(event: EditorEvents[K]) => void> };

/** The texgraph editor embedded in an element; see createEditor. */
export class TexgraphEditor {
  /** The element everything is drawn in (a child of the element you gave). */
  readonly element: HTMLDivElement;
  private readonly workspace: Workspace;
  private readonly session: DocumentSession;
  private readonly editor: Editor;
  private readonly readOnly: boolean;
  private readonly listeners: Listeners = {
    change: new Set(),
    compile: new Set(),
    error: new Set(),
    selection: new Set(),
  };
  private readonly cleanups: (() => void)[] = [];
  private lastSource: string | null = null;
  private lastErrors = '[]';
  private destroyed = false;
  private opened: readonly Diagnostic[];

  constructor(container: HTMLElement, options: EditorOptions = {}) {
    const doc = container.ownerDocument;
    this.readOnly = options.readOnly ?? false;
    // unknown node types open as placeholders (warnings), saved back unchanged: see app/readDocument
    const initial =
      options.graph === undefined
        ? { ok: true as const, doc: defaultGraph(), diagnostics: [] }
        : readDocument(options.graph);
    if (!initial.ok) {
      throw new Error(
        `createEditor: the graph does not open: ${initial.diagnostics
          .slice(0, 3)
          .map((d) => `${d.jsonPath?.join('.') ?? 'document'}: ${d.message}`)
          .join('; ')}`,
      );
    }
    this.opened = initial.diagnostics;
    this.cleanups.push(useEditorStyles(doc));
    const panels = { preview: options.panels?.preview ?? true, inspector: options.panels?.inspector ?? true };
    this.element = doc.createElement('div');
    this.element.className = [
      EMBED_CLASS,
      !panels.preview && !panels.inspector ? 'tg-embed-no-side' : '',
      panels.preview ? '' : 'tg-embed-no-preview',
      panels.inspector ? '' : 'tg-embed-no-inspector',
      this.readOnly ? 'tg-embed-read-only' : '',
    ]
      .filter(Boolean)
      .join(' ');
    applyTheme(this.element, options.theme);
    this.element.innerHTML = WORKSPACE_HTML;
    container.appendChild(this.element);
    // No WebGL2: the graph still edits, without pictures (the app does the same).
    this.workspace = new Workspace(this.element, initial.doc, {
      ownerDocument: doc,
      readOnly: this.readOnly,
      preview: panels.preview,
      inspector: panels.inspector,
      ...(options.shape ? { shape: options.shape } : {}),
      onSelection: (ids, active, path) => this.emit('selection', { nodes: [...ids], active, path: [...path] }),
    });
    this.session = this.workspace.session;
    this.editor = this.workspace.editor;
    const diagnostics = this.session.diagnostics;
    this.cleanups.push(
      this.session.onChange(({ doc: graph, origin }) => this.emit('change', { graph, origin })),
      // 'compile' when the source changed, 'error' when the errors did (the graph's and the main preview's driver)
      diagnostics.onCompiled((result) => {
        if (result.source && result.source !== this.lastSource) {
          this.lastSource = result.source;
          this.emit('compile', result);
        }
        this.reportErrors();
      }),
    );
    const main = this.session.main;
    if (main) this.cleanups.push(main.onChange(() => !diagnostics.scheduled && this.reportErrors()));
  }

  /**
   * What opening the graph said, for options.graph and then each setGraph that opened:
   * warnings that did not stop it, such as a file migrated from an older format or nodes
   * of unknown types opened as placeholders (an empty list when there was nothing to say).
   */
  get openDiagnostics(): readonly Diagnostic[] {
    return this.opened;
  }

  /** The current graph. */
  getGraph(): GraphDocument {
    return this.editor.doc;
  }

  /** Opens a graph (a document or JSON text). On errors nothing changes and the diagnostics say why. */
  setGraph(graph: GraphDocument | string): LoadResult {
    this.live();
    if (this.readOnly)
      return {
        ok: false,
        diagnostics: [
          {
            severity: 'error',
            code: 'read-only',
            message: 'this editor is read-only (createEditor option readOnly): setGraph is refused',
          },
        ],
      };
    const parsed = readDocument(graph);
    if (!parsed.ok) return { ok: false, diagnostics: parsed.diagnostics };
    this.editor.load(parsed.doc);
    this.opened = parsed.diagnostics;
    return { ok: true, diagnostics: parsed.diagnostics };
  }

  /** Adds a node of a library type (or "code") to the root graph, as one undo step; returns its id. */
  addNode(type: string, options: AddNodeOptions = {}): { ok: true; id: string } | { ok: false; message: string } {
    this.live();
    const doc = this.editor.doc;
    if (type !== CODE_TYPE && !nodeDefinition(type))
      return {
        ok: false,
        message: `there is no node type "${type}": use a library type such as "noise/perlin3" (see libraryNodes) or "code"`,
      };
    const id =
      options.id ??
      newId(
        doc.nodes.map((n) => n.id),
        type === CODE_TYPE ? 'code' : type.slice(type.lastIndexOf('/') + 1),
      );
    const c = this.editor.camera;
    const position = options.position ?? [Math.round(c.x - 80), Math.round(c.y - 40)];
    const node: NodeInstance = {
      id,
      type,
      position: [position[0], position[1]],
      params: { ...options.params },
      ...(options.label !== undefined ? { label: options.label } : {}),
      ...(type === CODE_TYPE ? { code: options.code ?? DEFAULT_CODE } : {}),
    };
    const ops: Operation[] = [{ kind: 'addNode', scope: ROOT, node }];
    const result = this.dispatch(ops, `Add ${nodeDefinition(type)?.title ?? 'Code'}`);
    return result.ok ? { ok: true, id } : result;
  }

  /** Wires output `from` to input `to` in the root graph (replacing the wire into `to`), as one undo step. */
  connect(from: PortRef, to: PortRef): EditResult {
    this.live();
    const problem = this.editor.connectProblem(from, to);
    if (problem) return { ok: false, message: problem };
    const edge = {
      id: newId(
        this.editor.doc.edges.map((e) => e.id),
        'e',
      ),
      from: { node: from.node, port: from.port },
      to: { node: to.node, port: to.port },
    };
    return this.dispatch([{ kind: 'connect', scope: ROOT, edge }], 'Connect');
  }

  /** Sets a parameter of a root-graph node (checked against the input's type), as one undo step. */
  setParameter(node: string, param: string, value: ParamValue): EditResult {
    this.live();
    const doc = this.editor.doc;
    const instance = doc.nodes.find((n) => n.id === node);
    if (!instance) return { ok: false, message: `there is no node "${node}" in the graph` };
    const resolved = resolvePorts(instance, doc, ROOT);
    const input = resolved.ok ? resolved.ports.inputs.find((p) => p.name === param) : undefined;
    if (!input)
      return {
        ok: false,
        message: `node "${node}" (${instance.type}) has no parameter "${param}"${resolved.ok ? `; its parameters: ${resolved.ports.inputs.map((p) => `"${p.name}"`).join(', ')}` : ''}`,
      };
    const wrong = checkParamValue(value, input.type);
    if (wrong) return { ok: false, message: `parameter "${param}" of node "${node}" is ${input.type}: ${wrong}` };
    return this.dispatch([{ kind: 'setParam', scope: ROOT, node, name: param, value }], 'Change parameter');
  }

  /** Undoes the last change; false when there is nothing to undo. */
  undo(): boolean {
    return this.runCommand('undo');
  }

  /** Redoes the last undone change; false when there is nothing to redo. */
  redo(): boolean {
    return this.runCommand('redo');
  }

  /** Runs one of the editor's commands (editor/commands/editorCommands.ts) when it applies; false when it does not. */
  private runCommand(id: string): boolean {
    this.live();
    const command = commandById(EDITOR_COMMANDS, id);
    if (this.readOnly || !(command.enabled?.(this.editor) ?? true)) return false;
    command.run(this.editor);
    return true;
  }

  /** The graph output as a PNG (the 2D view over [0, 1]²), rendered on this editor's GPU context. */
  async exportPNG(options: ExportPngOptions): Promise<Blob> {
    this.live();
    const device = this.session.device;
    if (!device) throw new Error('exportPNG needs WebGL2, which this browser does not offer');
    const png = await renderPng(device, this.editor.doc, options.width, options.height, {
      time: options.time ?? this.session.main?.time ?? 0,
    });
    if (typeof png === 'string') throw new Error(`exportPNG: ${png}`);
    return png;
  }

  /** Listens to an event; returns the function that stops listening. */
  on<K extends EditorEventName>(event: K, listener: (event: EditorEvents[K]) => void): () => void {
    const set = this.listeners[event] as Set<(event: EditorEvents[K]) => void>;
    if (!set) throw new Error(`there is no editor event "${String(event)}": use change, compile, error or selection`);
    set.add(listener);
    return () => set.delete(listener);
  }

  /** Removes the editor and frees everything it holds: DOM, listeners, timers, GPU programs and its WebGL context. */
  destroy(): void {
    if (this.destroyed) return;
    this.destroyed = true;
    for (const set of Object.values(this.listeners)) set.clear();
    for (const cleanup of this.cleanups.splice(0).reverse()) cleanup();
    this.workspace.dispose();
    this.element.remove();
  }

  private dispatch(ops: Operation[], label: string): EditResult {
    if (this.editor.store.dispatch({ ops, label })) return { ok: true };
    return { ok: false, message: this.editor.store.lastError ?? 'the change was refused' };
  }

  private emit<K extends EditorEventName>(event: K, value: EditorEvents[K]): void {
    for (const listener of [...(this.listeners[event] as Set<(event: EditorEvents[K]) => void>)]) listener(value);
  }

  /** The graph's errors (its last compile's and the main preview's), when they changed. */
  private reportErrors(): void {
    const compiled = this.session.diagnostics.lastCompile?.diagnostics.filter((d) => d.severity === 'error') ?? [];
    const all = [...compiled, ...(this.session.main?.lastError ?? [])];
    // The main preview compiles the same graph: its errors repeat the compiler's, plus the driver's.
    const seen = new Set<string>();
    const errors = all.filter((d) => {
      const k = `${d.code}\u0000${d.node ?? ''}\u0000${d.message}`;
      return !seen.has(k) && seen.add(k) !== undefined;
    });
    const key = JSON.stringify(errors);
    if (key === this.lastErrors) return;
    this.lastErrors = key;
    this.emit('error', errors);
  }

  private live(): void {
    if (this.destroyed) throw new Error('this texgraph editor was destroyed; create a new one with createEditor()');
  }
}

function applyTheme(element: HTMLElement, theme: EditorTheme | undefined): void {
  if (!theme) return;
  const vars: Record<string, string | undefined> = {
    '--accent': theme.accent,
    '--bg': theme.background,
    '--panel': theme.panel,
    '--text': theme.text,
    '--sans': theme.font,
  };
  for (const [name, value] of Object.entries(vars)) if (value !== undefined) element.style.setProperty(name, value);
}

/**
 * The whole editor inside `element` (give it a size: the editor fills it): graph,
 * previews, main preview and inspector. Throws when `options.graph` does not open.
 */
export function createEditor(element: HTMLElement, options?: EditorOptions): TexgraphEditor {
  return new TexgraphEditor(element, options);
}
