/**
 * The graph editor's edits of nodes, each one transaction and one undo step: add (from the
 * palette, a saved group, with a wire), delete, rename, colour, a parameter, the preview
 * mode, edit as code. A refused edit says why in the status bar and changes nothing.
 */
import type { Operation } from '../graph/operation';
import { newId } from '../graph/newId';
import type { NodeInstance, ParamValue, PortRef, Scope, Edge } from '../graph/types';
import { CODE_TYPE } from '../graph/types';
import type { EditorStore } from '../session/EditorStore';
import { toCodeNode } from './codeConversion';
import type { Point } from './geometry';
import { NODE_WIDTH } from './layout';
import type { NodeSelection } from './NodeSelection';
import type { PaletteEntry } from './paletteEntries';
import type { GroupCommands } from './scopes/GroupCommands';
import { ROOT_PATH, type ScopePath } from './scopes/scopePath';

/** What the edits use of the graph editor (Editor implements it). */
export interface EditsHost {
  readonly store: EditorStore;
  readonly groups: Pick<GroupCommands, 'insertSaved'>;
  readonly selected: NodeSelection;
  graphAt(path: ScopePath): { readonly nodes: readonly NodeInstance[]; readonly edges: readonly Edge[] };
  scopeOf(path: ScopePath): Scope;
  setSelection(ids: Iterable<string>, active: string | null | undefined, path: ScopePath): void;
  notify(message: string, kind: 'info' | 'error'): void;
}

export class NodeEdits {
  constructor(private readonly host: EditsHost) {}

  /** Adds a node from a palette entry at a world point of the graph at `path`, connecting a wire to it when asked; selects it. */
  add(
    entry: PaletteEntry,
    at: Point,
    connect: { from: PortRef; input: string } | undefined,
    path: ScopePath,
  ): string | null {
    const { store } = this.host;
    const g = this.host.graphAt(path);
    const scope = this.host.scopeOf(path);
    const base = entry.type === CODE_TYPE ? 'code' : entry.type.slice(entry.type.lastIndexOf('/') + 1);
    const ids = g.nodes.map((n) => n.id);
    const position: [number, number] = [Math.round(at.x - (connect ? 0 : NODE_WIDTH / 2)), Math.round(at.y - 12)];
    const ops: Operation[] = [];
    let node: NodeInstance = {
      id: newId(ids, base),
      type: entry.type,
      position,
      params: {},
      ...(entry.code !== undefined ? { code: entry.code } : {}),
    };
    if (entry.saved) {
      const inserted = this.host.groups.insertSaved(entry.saved, scope);
      if (typeof inserted === 'string') {
        this.host.notify(inserted, 'error');
        return null;
      }
      ops.push(...inserted.ops);
      node = { id: newId(ids, 'group'), type: 'group', group: inserted.group, position, params: {} };
    }
    ops.push({ kind: 'addNode', scope, node });
    if (connect) {
      const edge = {
        id: newId(
          g.edges.map((e) => e.id),
          'e',
        ),
        from: connect.from,
        to: { node: node.id, port: connect.input },
      };
      ops.push({ kind: 'connect', scope, edge });
    }
    if (!store.dispatch({ ops, label: `Add ${entry.title}` })) {
      this.host.notify(store.lastError ?? 'could not add the node', 'error');
      return null;
    }
    this.host.setSelection([node.id], node.id, path);
    return node.id;
  }

  /** Deletes the selected nodes (and their wires). */
  deleteSelection(): void {
    const { ids, path } = this.host.selected;
    if (ids.size === 0) return;
    const scope = this.host.scopeOf(path);
    const ops = [...ids].map((node) => ({ kind: 'removeNode' as const, scope, node }));
    this.host.store.dispatch({ ops, label: 'Delete' });
    this.host.setSelection([], undefined, path);
  }

  /** Sets a node's label (empty: back to the type's title); the node is in the selection's graph unless `path` says otherwise. */
  relabel(node: string, label: string, path: ScopePath = this.host.selected.path): void {
    const scope = this.host.scopeOf(path);
    this.host.store.dispatch({
      ops: [{ kind: 'relabel', scope, node, ...(label.trim() ? { label: label.trim() } : {}) }],
      label: 'Rename',
    });
  }

  /** Sets a node's colour (undefined: back to its category colour). */
  recolour(node: string, color: string | undefined, path: ScopePath = this.host.selected.path): void {
    const scope = this.host.scopeOf(path);
    this.host.store.dispatch({
      ops: [{ kind: 'recolour', scope, node, ...(color ? { color } : {}) }],
      label: 'Colour',
    });
  }

  /** Sets a parameter as one undo step. */
  setParam(node: string, name: string, value: ParamValue, path: ScopePath = this.host.selected.path): void {
    const scope = this.host.scopeOf(path);
    this.host.store.dispatch({ ops: [{ kind: 'setParam', scope, node, name, value }], label: 'Change parameter' });
  }

  /** Sets a node's preview mode ('slice', the default, is stored as none). */
  setPreviewMode(node: string, preview: NodeInstance['preview'], path: ScopePath = this.host.selected.path): void {
    const scope = this.host.scopeOf(path);
    this.host.store.dispatch({
      ops: [{ kind: 'setPreview', scope, node, ...(preview && preview !== 'slice' ? { preview } : {}) }],
      label: 'Preview mode',
    });
  }

  /** Turns a library node into a code node computing the same thing (codeConversion.ts), keeping id, wires and values. */
  convertToCode(id: string, path: ScopePath = ROOT_PATH): void {
    const node = this.host.graphAt(path).nodes.find((n) => n.id === id);
    if (!node) return;
    const replaced = toCodeNode(node);
    if (typeof replaced === 'string') return this.host.notify(replaced, 'error');
    const scope = this.host.scopeOf(path);
    if (this.host.store.dispatch({ ops: [{ kind: 'replaceNode', scope, node: replaced }], label: 'Edit as code' }))
      this.host.notify(`${replaced.label} is now a code node: edit its GLSL in place`, 'info');
    else this.host.notify(this.host.store.lastError ?? 'could not convert the node', 'error');
  }
}
