/**
 * The web app: the graph editor, the main preview and inspector beside it, menus, status
 * bar and debug overlay; autosave, files, share links, PNG and GLSL export, examples.
 */
import { compile } from '../compiler/compile';
import type { ParseResult } from '../graph/parseDocument';
import type { GraphDocument } from '../graph/types';
import type { Editor } from '../editor/Editor';
import type { Inspector } from '../editor/Inspector';
import type { MainPreview } from '../render/preview/MainPreview';
import type { PreviewService } from '../render/preview/PreviewService';
import type { WebGL2Device } from '../render/webgl2/WebGL2Device';
import type { CanvasRaster } from '../render/canvasRaster';
import type { DocumentSession } from '../session/DocumentSession';
import { Workspace, WORKSPACE_HTML } from './Workspace';
import { Autosave, type AutosaveStatus } from './autosave';
import { AutosaveRecovery, RECOVER_LABEL } from './AutosaveRecovery';
import { CodeGate } from './CodeGate';
import { CodeTrust } from './CodeTrust';
import { codeNodesOf } from './codeNodes';
import { diagnosticList } from './diagnosticList';
import { Notices } from './Notices';
import { placeholderSummary, readDocument } from './readDocument';
import { defaultGraph } from './defaultGraph';
import { showDialog } from './Dialog';
import { download, fileBase } from './download';
import { fetchExample, listExamples, type ExampleEntry } from './examples';
import { HelpOverlay } from './HelpOverlay';
import { pickFiles, pickTextFile } from './pickFile';
import { MESH_ACCEPT, MESH_FILE, UserMesh } from './UserMesh';
import { showPreviewState } from './previewBar';
import { MenuBar, type MenuItem } from './MenuBar';
import { renderPng } from './renderPng';
import { exportSetDialog } from './exportSetDialog';
import { decodeShareHash, encodeShareHash } from './shareLink';
import { MyNodes } from './MyNodes';
import { APP_COMMANDS, type AppCommandTarget } from './appCommands';
import { commandById, commandForKey, keyLabel, type Command } from '../editor/commands/command';
import { EDITOR_COMMANDS } from '../editor/commands/editorCommands';
import { savedEntry } from '../editor/paletteEntries';
import type { GroupDefinition, ViewState } from '../graph/types';
import { isPlaceholderNode } from '../session/placeholderNode';
import type { ClipboardData } from '../editor/clipboard';

/** Where an opened document came from: someone else's (code in it waits for the user) or the user's own. */
export type DocumentSource = 'untrusted' | 'trusted';

/** Options of the app. */
export interface AppOptions {
  /** The autosave store (main.ts reads the saved state through it before the app starts). */
  readonly autosave?: Autosave;
}

export class App implements AppCommandTarget {
  readonly root: HTMLElement;
  /** The document, its previews and errors. */
  readonly session: DocumentSession;
  readonly editor: Editor;
  readonly device: WebGL2Device | null;
  /** Where the graph canvas rasterizes: on the CPU when the GPU is software (render/canvasRaster.ts). */
  readonly raster: CanvasRaster;
  readonly previews: PreviewService | null;
  readonly main: MainPreview | null;
  readonly autosave: Autosave;
  /** Banners over the graph (untrusted code, autosave problems, placeholders). */
  readonly notices: Notices;
  /** Holds back code nodes of graphs from elsewhere until the user runs them. */
  readonly gate = new CodeGate();
  readonly trust: CodeTrust;
  readonly recovery: AutosaveRecovery;
  /** Groups saved as reusable nodes (the palette's My nodes). */
  readonly myNodes = new MyNodes();
  /** The user's mesh: opened, cached, and restored with the document. */
  readonly meshes: UserMesh;
  private readonly inspector: Inspector;
  private readonly help: HelpOverlay;
  private readonly statusText: HTMLElement;
  private readonly statsEl: HTMLElement;
  private readonly debugEl: HTMLElement;
  private examples: ExampleEntry[] = [];
  /** Milliseconds from navigation start to the first preview on screen, the main preview's or a node's (null before it). */
  firstPreviewMs: number | null = null;
  /** ...to the main preview's first picture, and to the first node preview (start-up figures). */
  firstMainPreviewMs: number | null = null;
  firstNodePreviewMs: number | null = null;
  private statusTimer: ReturnType<typeof setTimeout> | null = null;

  constructor(root: HTMLElement, initial: GraphDocument, options: AppOptions = {}) {
    this.root = root;
    this.autosave = options.autosave ?? new Autosave();
    root.classList.add('tg-app');
    root.innerHTML = `
      <header class="tg-topbar"><div class="tg-brand"><span class="tg-logo"></span>texgraph</div><div class="tg-menus"></div>
        <div class="tg-docname" title="Document name"></div><div class="tg-spacer"></div>
        <button class="tg-btn" data-action="share" title="Copy a link that holds this graph">Share link</button>
        <button class="tg-btn tg-icon-btn" data-action="help" title="Keyboard shortcuts (?)">?</button></header>
      ${WORKSPACE_HTML}
      <footer class="tg-status"><span class="tg-status-text"></span><span class="tg-spacer"></span><span class="tg-stats"></span>
        <button class="tg-btn tg-small" data-action="debug" title="Debug overlay">Debug</button></footer>
      <div class="tg-debug" hidden></div>`;
    this.statusText = root.querySelector('.tg-status-text')!;
    this.statsEl = root.querySelector('.tg-stats')!;
    this.debugEl = root.querySelector('.tg-debug')!;
    // ?raster=cpu|gpu overrides the choice (benchmarks compare both in one run)
    const asked = new URLSearchParams(location.search).get('raster');
    const workspace = new Workspace(root, initial, {
      compiler: this.gate.compiler,
      ...(asked === 'cpu' || asked === 'gpu' ? { raster: asked } : {}),
      status: (m, k) => this.status(m, k),
      onView: () => this.save(),
      beforePaste: (data) => this.checkPaste(data),
    });
    this.session = workspace.session;
    this.editor = workspace.editor;
    this.inspector = workspace.inspector!;
    this.device = this.session.device;
    this.raster = this.session.raster;
    this.previews = this.session.previews;
    this.main = this.session.main;
    if (this.session.deviceError) this.status(this.session.deviceError, 'error');
    this.notices = new Notices(root.querySelector('.tg-graph')!);
    this.trust = new CodeTrust(
      this.gate,
      this.notices,
      () => this.editor,
      () => {
        this.recompilePreviews();
        // the autosave forgets that the code was held back
        this.save();
      },
    );
    this.recovery = new AutosaveRecovery(
      this.autosave,
      this.notices,
      root,
      (m, k) => this.status(m, k),
      (text, trusted) => {
        // the dialog that lists the records may still be open over the graph
        this.root.querySelector('.tg-modal-backdrop')?.remove();
        void this.openText(text, 'the set-aside autosave', trusted ? 'trusted' : 'untrusted');
      },
    );
    void this.recovery.refresh();
    this.autosave.onStatus((s) => this.onAutosave(s));
    this.inspector.saved = {
      save: (def) => void this.saveGroup(def),
      savedFor: (def) => (def.origin ? this.myNodes.get(def.origin.id) : undefined),
    };
    this.editor.setSavedEntries(() => this.myNodes.all.map(savedEntry));
    this.myNodes.onChange(() => this.inspector.update());
    this.help = new HelpOverlay(root);
    this.meshes = new UserMesh({
      root,
      session: this.session,
      notices: this.notices,
      status: (m, k) => this.status(m, k),
      openMeshDialog: () => this.openMeshDialog(),
    });
    this.buildMenus();
    // time to the first preview on screen, from navigation start (a performance target: < 2 s)
    this.main?.onChange(() => {
      if (this.firstMainPreviewMs === null && this.main?.framesDrawn) this.firstMainPreviewMs = performance.now();
      this.firstPreviewMs ??= this.firstMainPreviewMs;
      this.updateMainError();
    });
    this.previews?.onChange((keys) => {
      if (this.firstNodePreviewMs === null && keys.some((k) => (this.previews?.get(k)?.version ?? 0) > 0))
        this.firstNodePreviewMs = performance.now();
      this.firstPreviewMs ??= this.firstNodePreviewMs;
      this.updateStats();
    });
    this.diagnostics.onChange(() => this.updateStats());
    this.session.onChange(() => {
      this.save();
      this.updateName();
      this.updateStats();
    });
    root.querySelector('[data-action=share]')!.addEventListener('click', () => void this.share());
    root.querySelector('[data-action=help]')!.addEventListener('click', () => this.toggleHelp());
    root.querySelector('[data-action=debug]')!.addEventListener('click', () => {
      this.debugEl.hidden = !this.debugEl.hidden;
      this.updateStats();
    });
    this.listenKeys();
    this.listenDrop();
    this.updateName();
    setInterval(() => this.updateStats(), 500);
    void listExamples().then((list) => (this.examples = list));
    window.addEventListener('pagehide', () => void this.autosave.flush());
  }

  /** Compile/link/draw counts (the debug overlay and the tests read them). */
  stats(): {
    shaderCompiles: number;
    programLinks: number;
    draws: number;
    cachedPrograms: number;
    frames: number;
    lastFrameMs: number;
    autosaves: number;
    autosaveFailures: number;
    heldTargets: number;
  } {
    const s = this.previews?.stats ?? { shaderCompiles: 0, programLinks: 0, draws: 0, cachedPrograms: 0 };
    return {
      shaderCompiles: s.shaderCompiles,
      programLinks: s.programLinks,
      draws: s.draws,
      cachedPrograms: s.cachedPrograms,
      frames: this.editor.canvas.frames,
      lastFrameMs: this.editor.canvas.lastFrameMs,
      autosaves: this.autosave.saves,
      autosaveFailures: this.autosave.failures,
      heldTargets: this.gate.refused,
    };
  }

  /** Autosave failures stay on screen (a notice) until a save works again. */
  private onAutosave(s: AutosaveStatus): void {
    if (s.kind === 'saved') {
      this.notices.close('autosave');
      this.status('Autosave works again: your graph is saved in this browser', 'info');
      return;
    }
    this.status(s.message, 'error');
    this.notices.show({
      id: 'autosave',
      kind: 'error',
      message: `${s.message} It is tried again on your next change.`,
      actions: [{ label: 'Save to a file', primary: true, keepOpen: true, run: () => this.saveFile() }],
    });
  }

  /** Compiles every preview again (after Run code): programs already linked come from the cache. */
  private recompilePreviews(): void {
    this.session.recompile();
    // the inspector lists the node's problems: "code not run" goes once the previews have compiled
    void this.session.whenIdle().then(() => this.inspector.update());
  }

  private get diagnostics(): DocumentSession['diagnostics'] {
    return this.session.diagnostics;
  }

  /** Pasted nodes from elsewhere: code in them waits for Run code, unknown types are named. */
  private checkPaste(data: ClipboardData): void {
    // code already in this (trusted) graph is the user's: duplicating it is not someone else's code
    const own = new Set(codeNodesOf(this.editor.doc).map((c) => c.code));
    if (!this.gate.holding) this.trust.untrusted(data, 'The pasted nodes contain', (c) => !own.has(c.code));
    const unknown = [
      ...new Set(
        [...data.nodes, ...Object.values(data.groups ?? {}).flatMap((g) => g.nodes)]
          .filter((n) => isPlaceholderNode(n))
          .map((n) => n.type),
      ),
    ];
    if (unknown.length)
      this.status(
        `Pasted nodes of types this version does not know (${unknown.join(', ')}): kept as placeholders, saved unchanged`,
        'info',
      );
  }

  private updateStats(): void {
    const s = this.stats();
    const errors = this.diagnostics.all().length;
    this.statsEl.textContent = `${errors ? `${errors} error${errors > 1 ? 's' : ''}  ·  ` : ''}${this.editor.doc.nodes.length} nodes  ·  ${Math.round(this.editor.camera.zoom * 100)}%`;
    this.statsEl.classList.toggle('has-errors', errors > 0);
    const ds = document.body.dataset;
    ds.shaderCompiles = String(s.shaderCompiles);
    ds.programLinks = String(s.programLinks);
    ds.draws = String(s.draws);
    if (!this.debugEl.hidden) {
      this.debugEl.textContent = `shader compiles ${s.shaderCompiles}\nprogram links   ${s.programLinks}\ndraws           ${s.draws}\ncached programs ${s.cachedPrograms}\ncanvas frames   ${s.frames}\nlast frame      ${s.lastFrameMs.toFixed(1)} ms\nautosaves       ${s.autosaves}${s.autosaveFailures ? ` (${s.autosaveFailures} failed)` : ''}\ncode held back  ${s.heldTargets}\nrenderer        ${this.device?.info.renderer ?? 'none'}`;
    }
  }

  private updateMainError(): void {
    showPreviewState(this.root, this.main);
  }

  private updateName(): void {
    this.root.querySelector('.tg-docname')!.textContent = this.editor.doc.name ?? 'Untitled';
    document.title = `${this.editor.doc.name ?? 'Untitled'} — texgraph`;
  }

  /** A status-bar message (errors stay longer). */
  status(message: string, kind: 'info' | 'error' = 'info'): void {
    if (!this.statusText) return;
    this.statusText.textContent = message;
    this.statusText.className = `tg-status-text ${kind}`;
    if (this.statusTimer) clearTimeout(this.statusTimer);
    this.statusTimer = setTimeout(() => (this.statusText.textContent = ''), kind === 'error' ? 12000 : 5000);
  }

  /** Schedules an autosave of the graph and view. */
  save(): void {
    const c = this.editor.camera;
    this.autosave.schedule({
      doc: this.editor.doc,
      view: withPath({ x: c.x, y: c.y, zoom: c.zoom }, c.path),
      ...(this.gate.holding ? { codeHeld: true } : {}),
    });
  }

  private docWithView(): GraphDocument {
    const c = this.editor.camera;
    return {
      ...this.editor.doc,
      view: withPath(
        { x: Math.round(c.x * 100) / 100, y: Math.round(c.y * 100) / 100, zoom: Math.round(c.zoom * 1000) / 1000 },
        c.path,
      ),
    };
  }

  // ---- My nodes ------------------------------------------------------------------------

  /** Saves a group as a reusable node (over the one it came from), and links the document's definition to that version. */
  async saveGroup(def: GroupDefinition): Promise<void> {
    const node = await this.myNodes.save(def, this.editor.doc);
    const current = this.editor.doc.groups[def.id];
    if (current && (current.origin?.id !== node.id || current.origin.version !== node.version)) {
      this.editor.store.dispatch({
        ops: [{ kind: 'replaceGroup', group: { ...current, origin: { id: node.id, version: node.version } } }],
        label: 'Save to My nodes',
      });
    }
    this.status(
      `Saved “${node.name}” to My nodes${node.version > 1 ? ` (version ${node.version})` : ''}: Shift A lists it under My nodes, in every graph`,
      'info',
    );
  }

  private exportMyNodes(): void {
    if (this.myNodes.all.length === 0)
      return this.status('My nodes is empty: select a group node and use “Save to My nodes” in the inspector', 'info');
    download('my-nodes.texgraph-nodes.json', this.myNodes.exportText());
    this.status(`Exported ${this.myNodes.all.length} saved node${this.myNodes.all.length > 1 ? 's' : ''}`, 'info');
  }

  private importMyNodes(): void {
    pickTextFile('.json,application/json', (text, name) => void this.importMyNodesText(text, name));
  }

  /** Adds the saved nodes of an exported file to My nodes. */
  async importMyNodesText(text: string, source: string): Promise<void> {
    const r = await this.myNodes.importText(text);
    const what = `${r.added} added, ${r.updated} updated${r.kept ? `, ${r.kept} already there` : ''}`;
    if (r.problems.length)
      this.status(`${source}: ${what}; ${r.problems.length} not imported: ${r.problems[0]}`, 'error');
    else this.status(`Imported My nodes from ${source}: ${what}`, 'info');
    if (r.warnings.length)
      this.notices.show({
        id: 'my-nodes-import',
        kind: 'warning',
        message: `${source}: ${r.warnings.length} node${r.warnings.length > 1 ? 's' : ''} of unknown types, kept as placeholders: ${r.warnings[0]}${r.warnings.length > 1 ? ` (and ${r.warnings.length - 1} more)` : ''}`,
      });
  }

  // ---- files -------------------------------------------------------------------------

  /**
   * Opens JSON text as the document; on failure shows why and keeps the current graph.
   * Unknown node types open as placeholders; code nodes of an untrusted source wait for Run code.
   */
  async openText(text: string, source: string, from: DocumentSource = 'untrusted'): Promise<boolean> {
    const result = readDocument(text);
    if (!result.ok) {
      const list = document.createElement('div');
      const intro = document.createElement('p');
      intro.textContent = `${source} could not be opened; your current graph is unchanged.`;
      list.append(intro, diagnosticList(result.diagnostics));
      await showDialog(this.root, 'This file did not open', list);
      return false;
    }
    // before the document reaches the previews: held code never compiles
    if (from === 'trusted' || !this.trust.untrusted(result.doc)) this.trust.trusted();
    this.editor.load(result.doc);
    this.save();
    this.status(`Opened ${source}`, 'info');
    this.showWarnings(result, source);
    return true;
  }

  /** Warnings of an opened document: placeholders get a notice, other warnings the status bar. */
  showWarnings(result: ParseResult, source: string): void {
    this.notices.close('placeholders');
    const summary = placeholderSummary(result);
    const warnings = result.diagnostics.filter((d) => d.severity === 'warning');
    if (summary) {
      // "the shared link" starts the sentence; a file name stays as it is
      const what = /^(the|your) /.test(source) ? source.charAt(0).toUpperCase() + source.slice(1) : source;
      this.notices.show({
        id: 'placeholders',
        kind: 'warning',
        message: `${what}: ${summary}`,
        details: diagnosticList(
          warnings.filter((d) => d.code === 'unknown-node-type'),
          8,
        ),
      });
    } else if (warnings.length) {
      this.status(
        `Opened ${source} with ${warnings.length} warning${warnings.length > 1 ? 's' : ''}: ${warnings[0].message}`,
        'info',
      );
    }
  }

  openFileDialog(): void {
    pickTextFile('.json,.texgraph,application/json', (text, name) => void this.openText(text, name));
  }

  /** File → Open mesh…: a .glb, .obj, or a .gltf chosen with its files. */
  openMeshDialog(): void {
    pickFiles(MESH_ACCEPT, (files) => void this.meshes.open(files));
  }

  saveFile(): void {
    download(`${fileBase(this.editor.doc.name)}.texgraph.json`, JSON.stringify(this.docWithView(), null, 2));
    this.status('Saved the graph file', 'info');
  }

  private exportGlsl(): void {
    const result = compile(this.editor.doc);
    const error = result.diagnostics.find((d) => d.severity === 'error');
    if (!result.source || error) {
      this.status(`Cannot export GLSL: ${error?.message ?? 'the graph has no output'}`, 'error');
      return;
    }
    download(`${fileBase(this.editor.doc.name)}.frag`, result.source, 'text/plain');
  }

  async exportPngDialog(): Promise<void> {
    if (!this.device) return this.status('PNG export needs WebGL2', 'error');
    if (this.trust.holding && codeNodesOf(this.editor.doc).length)
      return this.status(
        'Export PNG: the graph has code nodes whose code has not run; choose Run code in the notice first',
        'error',
      );
    const form = document.createElement('div');
    form.className = 'tg-form';
    form.innerHTML = `<label>Width <input name="w" type="number" min="16" max="8192" value="1024"></label><label>Height <input name="h" type="number" min="16" max="8192" value="1024"></label>`;
    const choice = await showDialog(this.root, 'Export PNG', form, [
      { label: 'Cancel', value: 'cancel' },
      { label: 'Export', primary: true, value: 'ok' },
    ]);
    if (choice !== 'ok') return;
    const w = Math.round(Number(form.querySelector<HTMLInputElement>('[name=w]')!.value));
    const h = Math.round(Number(form.querySelector<HTMLInputElement>('[name=h]')!.value));
    if (!(w >= 1 && h >= 1))
      return this.status('Export PNG: width and height must be whole numbers of at least 1 pixel', 'error');
    this.status(`Rendering a ${w}×${h} PNG…`, 'info');
    // what the 2D view shows (its pan and zoom), at the time the main preview is at
    const png = await renderPng(this.device, this.editor.doc, w, h, {
      slice: this.main?.slice,
      time: this.main?.time ?? 0,
    });
    if (typeof png === 'string') return this.status(`Export PNG: ${png}`, 'error');
    download(`${fileBase(this.editor.doc.name)}-${w}x${h}.png`, png);
    this.status(`Exported a ${w}×${h} PNG`, 'info');
  }

  exportTextureSetDialog(): Promise<void> {
    return exportSetDialog({
      root: this.root,
      device: this.device,
      doc: this.editor.doc,
      codeHeld: this.trust.holding && codeNodesOf(this.editor.doc).length > 0,
      mesh: this.meshes.current,
      status: (message, kind) => this.status(message, kind),
    });
  }

  private async share(): Promise<void> {
    const hash = await encodeShareHash(this.docWithView());
    const url = `${location.origin}${location.pathname}${hash}`;
    history.replaceState(null, '', hash);
    try {
      await navigator.clipboard.writeText(url);
      this.status(`Link copied (${Math.ceil(url.length / 1024)} KB): it holds the whole graph`, 'info');
    } catch {
      this.status('The link is in the address bar (the clipboard was not available)', 'info');
    }
  }

  private async openExample(e: ExampleEntry): Promise<void> {
    const text = await fetchExample(e.file);
    if (text === null)
      return this.status(`The example ${e.title} is not available (examples/${e.file} is missing)`, 'error');
    await this.openText(text, `the example ${e.title}`, 'trusted');
  }

  private newDocument(): void {
    this.trust.trusted();
    this.notices.close('placeholders');
    this.editor.load({
      format: 'texgraph/1',
      name: 'Untitled',
      nodes: [{ id: 'output1', type: 'output/surface', position: [0, 0], params: {} }],
      edges: [],
      groups: {},
    });
    this.save();
  }

  // ---- chrome --------------------------------------------------------------------------

  toggleHelp(): void {
    this.help.toggle();
  }

  hideHelp(): void {
    this.help.hide();
  }

  get helpOpen(): boolean {
    return !this.help.element.hidden;
  }

  private buildMenus(): void {
    const ed = this.editor;
    // a command's entry: its label and keys from the registry, greyed out where it does not apply
    const entry = <T>(commands: readonly Command<T>[], target: T, id: string): MenuItem => {
      const c = commandById(commands, id);
      return {
        label: c.label,
        shortcut: keyLabel(c),
        ...((c.enabled?.(target) ?? true) ? { action: () => c.run(target) } : {}),
      };
    };
    const app = (id: string) => entry(APP_COMMANDS, this as AppCommandTarget, id);
    const edit = (id: string) => entry(EDITOR_COMMANDS, ed, id);
    const bar = new MenuBar([
      {
        title: 'File',
        items: (): MenuItem[] => [
          { label: 'New', action: () => this.newDocument() },
          app('open'),
          app('open-mesh'),
          app('save'),
          { label: '-' },
          app('export-png'),
          app('export-texture-set'),
          { label: 'Export GLSL', action: () => this.exportGlsl() },
          { label: 'Copy share link', action: () => void this.share() },
          { label: '-' },
          { label: 'Export My nodes…', action: () => this.exportMyNodes() },
          { label: 'Import My nodes…', action: () => this.importMyNodes() },
          ...(this.recovery.available
            ? [
                { label: '-' },
                { label: RECOVER_LABEL, id: 'recover-autosave', action: () => void this.recovery.openDialog() },
              ]
            : []),
        ],
      },
      {
        title: 'Edit',
        // from the menu, the palette opens in the view (not at the pointer, which is on the menu)
        items: () => [
          edit('undo'),
          edit('redo'),
          { label: '-' },
          { ...edit('add-node'), action: () => ed.openPalette({ x: ed.camera.width / 2, y: ed.camera.height / 3 }) },
          edit('duplicate'),
          edit('copy'),
          edit('paste'),
          edit('delete'),
          { label: '-' },
          edit('select-all'),
        ],
      },
      {
        title: 'View',
        items: () => [
          edit('frame-all'),
          edit('frame-selected'),
          edit('zoom-in'),
          edit('zoom-out'),
          { label: '-' },
          {
            label: 'Debug overlay',
            action: () => this.root.querySelector<HTMLButtonElement>('[data-action=debug]')!.click(),
          },
        ],
      },
      {
        title: 'Examples',
        items: () => this.examples.map((e) => ({ label: e.title, id: e.file, action: () => void this.openExample(e) })),
      },
      { title: 'Help', items: () => [app('help')] },
    ]);
    this.root.querySelector('.tg-menus')!.appendChild(bar.element);
  }

  private listenKeys(): void {
    window.addEventListener('keydown', (e) => {
      const t = e.target as HTMLElement | null;
      if (t && (t.isContentEditable || t.tagName === 'INPUT' || t.tagName === 'TEXTAREA')) return;
      const command = commandForKey(APP_COMMANDS, 'app', e);
      if (!command) return;
      command.run(this);
      e.preventDefault();
    });
  }

  private listenDrop(): void {
    this.root.addEventListener('dragover', (e) => {
      if (e.dataTransfer?.types.includes('Files')) {
        e.preventDefault();
        this.root.classList.add('tg-dropping');
      }
    });
    this.root.addEventListener('dragleave', (e) => {
      if (e.target === this.root || !this.root.contains(e.relatedTarget as Node))
        this.root.classList.remove('tg-dropping');
    });
    this.root.addEventListener('drop', (e) => {
      e.preventDefault();
      this.root.classList.remove('tg-dropping');
      const files = [...(e.dataTransfer?.files ?? [])];
      // a mesh (a .gltf comes with its .bin and images) is opened as one, never read as a document
      if (files.some((f) => MESH_FILE.test(f.name))) return void this.meshes.open(files);
      const file = files[0];
      if (file) void file.text().then((t) => this.openText(t, file.name));
    });
  }

  /** Restores the shared graph in the URL hash, if any; true when one was opened. */
  async openShareHash(): Promise<boolean> {
    try {
      const text = await decodeShareHash(location.hash);
      if (text === null) return false;
      return await this.openText(text, 'the shared link');
    } catch {
      this.status('The shared link is damaged (its graph could not be decompressed)', 'error');
      return false;
    }
  }
}

/** The document the app opens when nothing is saved: the marble example, else the built-in one. */
export async function startingDocument(): Promise<GraphDocument> {
  const text = await fetchExample('marble.json');
  if (text !== null) {
    const parsed = readDocument(text);
    if (parsed.ok) return parsed.doc;
  }
  return defaultGraph();
}

/** A view with the group path the camera is in, when it is in one. */
function withPath(view: ViewState, path: readonly string[] | undefined): ViewState {
  return path && path.length ? { ...view, path } : view;
}
