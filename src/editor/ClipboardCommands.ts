/** Copy, paste and duplicate in the graph editor: nodes as JSON on the system clipboard, with a fallback for pages without clipboard access. */
import type { Operation } from '../graph/operation';
import { screenToWorld } from './camera';
import { copyNodes, instantiate, parseClipboard, type ClipboardData } from './clipboard';
import type { Camera } from './camera';
import { union, type Point } from './geometry';
import type { GroupCommands } from './scopes/GroupCommands';
import type { Scene } from './scopes/Scene';
import type { ScopePath } from './scopes/scopePath';
import type { EditorStore } from '../session/EditorStore';
import type { GraphDocument, NodeInstance, Edge, Scope } from '../graph/types';

/** What copy and paste use of the graph editor (Editor implements it). */
export interface ClipboardHost {
  readonly doc: GraphDocument;
  readonly store: EditorStore;
  readonly scene: Scene;
  readonly camera: Camera;
  readonly canvas: { readonly pointer: Point };
  readonly groups: Pick<GroupCommands, 'pasteGroups'>;
  readonly selection: ReadonlySet<string>;
  readonly selectionPath: ScopePath;
  graphAt(path: ScopePath): { readonly nodes: readonly NodeInstance[]; readonly edges: readonly Edge[] };
  scopeOf(path: ScopePath): Scope;
  pathAt(screen: Point): ScopePath;
  setSelection(ids: Iterable<string>, active?: string | null, path?: ScopePath): void;
  notify(message: string, kind: 'info' | 'error'): void;
}

export class ClipboardCommands {
  /** What was copied last, for pages that may not read the system clipboard. */
  private fallback = '';

  constructor(
    private readonly editor: ClipboardHost,
    /** Sees pasted nodes before they reach the document (the app holds back code from elsewhere). */
    private readonly beforePaste?: (data: ClipboardData) => void,
  ) {}

  /** Duplicates the selected nodes with the wires among them, offset a little. */
  duplicate(): void {
    const ed = this.editor;
    const g = ed.graphAt(ed.selectionPath);
    const data = copyNodes(g.nodes, g.edges, ed.selection, ed.doc.groups);
    if (data.nodes.length === 0) return;
    const box = union(data.nodes.map((n) => ({ x: n.position[0], y: n.position[1], w: 0, h: 0 })))!;
    this.pasteData(data, [box.x + 40, box.y + 40], 'Duplicate', ed.selectionPath);
  }

  /** Copies the selection as JSON to the system clipboard (and the fallback). */
  async copy(): Promise<void> {
    const ed = this.editor;
    const g = ed.graphAt(ed.selectionPath);
    const data = copyNodes(g.nodes, g.edges, ed.selection, ed.doc.groups);
    if (data.nodes.length === 0) return;
    const text = JSON.stringify(data, null, 1);
    this.fallback = text;
    try {
      await navigator.clipboard.writeText(text);
      ed.notify(`Copied ${data.nodes.length} node${data.nodes.length > 1 ? 's' : ''}`, 'info');
    } catch {
      ed.notify('Copied (this page may not write the system clipboard: paste works in this tab)', 'info');
    }
  }

  /** Pastes nodes from the clipboard (or `text`) at the pointer, into the graph under it. */
  async paste(text?: string): Promise<void> {
    const ed = this.editor;
    let source = text;
    if (source === undefined) {
      try {
        source = await navigator.clipboard.readText();
      } catch {
        source = this.fallback;
      }
    }
    const data = parseClipboard(source ?? '') ?? parseClipboard(this.fallback);
    if (!data) {
      ed.notify('Nothing to paste: the clipboard holds no texgraph nodes', 'error');
      return;
    }
    // into the graph under the pointer, at the pointer
    const pointer = ed.canvas.pointer;
    const path = ed.pathAt(pointer);
    const at = screenToWorld(ed.scene.convert(ed.camera, path), pointer);
    this.beforePaste?.(data);
    this.pasteData(data, [Math.round(at.x), Math.round(at.y)], 'Paste', path);
  }

  private pasteData(data: ClipboardData, at: readonly [number, number], label: string, path: ScopePath): void {
    const ed = this.editor;
    const g = ed.graphAt(path);
    const scope = ed.scopeOf(path);
    const groups = ed.groups.pasteGroups(data, scope);
    if (typeof groups === 'string') return ed.notify(groups, 'error');
    const { nodes, edges } = instantiate(
      groups.data,
      g.nodes.map((n) => n.id),
      g.edges.map((e) => e.id),
      at,
    );
    const ops: Operation[] = [
      ...groups.ops,
      ...nodes.map((node) => ({ kind: 'addNode' as const, scope, node })),
      ...edges.map((edge) => ({ kind: 'addEdge' as const, scope, edge })),
    ];
    if (!ed.store.dispatch({ ops, label })) ed.notify(ed.store.lastError ?? 'could not paste', 'error');
    else
      ed.setSelection(
        nodes.map((n) => n.id),
        undefined,
        path,
      );
  }
}
