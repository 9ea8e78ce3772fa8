/**
 * What the user does with groups, as editor commands: Ctrl+G groups the selection (and
 * offers to name the group), Ctrl+Alt+G ungroups, Tab zooms into the group under the
 * cursor or back out of the one the view is in, the breadcrumb zooms out to a level;
 * interface edits and promoting a parameter for the inspector; inserting saved nodes and
 * pasting group nodes with their definitions. Each command is one transaction, one undo step.
 */
import type { Operation } from '../../graph/operation';
import type {
  GraphDocument,
  GroupDefinition,
  InterfacePort,
  NodeInstance,
  ParamValue,
  PortType,
  Scope,
} from '../../graph/types';
import { GROUP_INPUT_TYPE, GROUP_OUTPUT_TYPE, GROUP_TYPE, OUTPUT_TYPE } from '../../graph/types';
import { newId } from '../../graph/newId';
import { isPortType } from '../../graph/portCompatible';
import { promoteParamOps } from '../../graph/promoteParam';
import type { Camera } from '../camera';
import { clamp, type Point, type Rect } from '../geometry';
import type { EditorStore } from '../../session/EditorStore';
import type { NodeLayout } from '../layout';
import type { ClipboardData } from '../clipboard';
import type { Scene } from './Scene';
import type { SceneHit } from './hitScene';
import { insertGroups, renameGroupRef } from './groupClosure';
import type { SavedNode } from './savedNode';
import { graphAtPath, isPrefix, type ScopePath } from './scopePath';

/** What the commands need of the editor. */
export interface GroupHost {
  readonly store: EditorStore;
  readonly scene: Scene;
  readonly camera: Camera;
  readonly selection: ReadonlySet<string>;
  readonly selectionPath: ScopePath;
  readonly viewPath: ScopePath;
  setSelection(ids: Iterable<string>, active?: string | null, path?: ScopePath): void;
  animateTo(target: Camera, animate: boolean, ms?: number): void;
  hitAtScreen(screen: Point): SceneHit;
  screenRectOf(rect: Rect, path: ScopePath): Rect;
  textEntry(rect: Rect, value: string, commit: (text: string) => void, onTab?: () => void): void;
  notify(message: string, kind: 'info' | 'error'): void;
}

/** How long Tab's zoom into or out of a group takes (ms): long enough to see where you go. */
export const ENTER_MS = 480;

export class GroupCommands {
  constructor(private readonly host: GroupHost) {}

  private get doc(): GraphDocument {
    return this.host.store.doc;
  }

  private dispatch(ops: Operation[], label: string): boolean {
    if (this.host.store.dispatch({ ops, label })) return true;
    this.host.notify(this.host.store.lastError ?? `could not ${label.toLowerCase()}`, 'error');
    return false;
  }

  /** The selected nodes Ctrl+G would group (never the output nor a group's inputs and outputs), and those it leaves. */
  groupable(): { readonly ids: readonly string[]; readonly fixed: number } {
    const g = graphAtPath(this.doc, this.host.selectionPath);
    if (!g) return { ids: [], fixed: 0 };
    const selected = g.nodes.filter((n) => this.host.selection.has(n.id));
    const isFixed = (n: NodeInstance) =>
      n.type === OUTPUT_TYPE || n.type === GROUP_INPUT_TYPE || n.type === GROUP_OUTPUT_TYPE;
    return { ids: selected.filter((n) => !isFixed(n)).map((n) => n.id), fixed: selected.filter(isFixed).length };
  }

  /** The selected group nodes Ctrl+Alt+G would ungroup. */
  ungroupable(): readonly string[] {
    const g = graphAtPath(this.doc, this.host.selectionPath);
    return g ? g.nodes.filter((n) => this.host.selection.has(n.id) && n.type === GROUP_TYPE).map((n) => n.id) : [];
  }

  /** Ctrl+G: the selection becomes one group node (wires across become its ports), then its name is asked for. */
  groupSelection(): void {
    const path = this.host.selectionPath;
    const g = graphAtPath(this.doc, path);
    if (!g) return;
    const { ids, fixed } = this.groupable();
    if (ids.length === 0) {
      this.host.notify(
        fixed
          ? 'The output and a group’s inputs and outputs stay where they are: select other nodes to group'
          : 'Select the nodes to group first (click, Shift-click or Ctrl-drag a box), then Ctrl+G',
        'info',
      );
      return;
    }
    const group = newId(Object.keys(this.doc.groups), 'group');
    const instance = newId(
      g.nodes.map((n) => n.id),
      'group',
    );
    if (!this.dispatch([{ kind: 'group', scope: g.scope, nodes: ids, group, instance, name: 'Group' }], 'Group'))
      return;
    this.host.setSelection([instance], instance, path);
    this.host.notify(
      `Grouped ${ids.length} node${ids.length > 1 ? 's' : ''}: name the group, zoom in (or Tab) to see inside, Ctrl+Alt+G ungroups`,
      'info',
    );
    const l = this.host.scene.layouts(path).get(instance);
    if (l) this.renameGroup(l.node, path, this.host.screenRectOf(l.header, path));
  }

  /** Ctrl+Alt+G: each selected group node is replaced by its contents; the restored nodes are selected. */
  ungroupSelection(): void {
    const path = this.host.selectionPath;
    const g = graphAtPath(this.doc, path);
    if (!g) return;
    const groups = this.ungroupable();
    if (groups.length === 0) return this.host.notify('Select a group node to ungroup', 'info');
    const before = new Set(g.nodes.map((n) => n.id));
    if (
      !this.dispatch(
        groups.map((node) => ({ kind: 'ungroup' as const, scope: g.scope, node })),
        'Ungroup',
      )
    )
      return;
    const after = graphAtPath(this.doc, path)?.nodes ?? [];
    this.host.setSelection(
      after.filter((n) => !before.has(n.id)).map((n) => n.id),
      undefined,
      path,
    );
  }

  /** Renames a group definition through a text entry over a group node's header; false for other nodes. */
  renameFromHeader(node: NodeInstance, path: ScopePath, rect: Rect): boolean {
    if (node.type !== GROUP_TYPE || node.group === undefined || !Object.hasOwn(this.doc.groups, node.group))
      return false;
    this.renameGroup(node, path, rect);
    return true;
  }

  private renameGroup(node: NodeInstance, path: ScopePath, rect: Rect): void {
    const def =
      node.group !== undefined && Object.hasOwn(this.doc.groups, node.group) ? this.doc.groups[node.group] : undefined;
    if (!def) return;
    this.host.textEntry(
      { x: rect.x, y: rect.y, w: Math.max(160, rect.w), h: Math.max(22, rect.h) },
      node.label ?? def.name,
      (text) => {
        const name = text.trim();
        if (!name) return;
        // the label, when the node has one, is what the header shows
        const ops: Operation[] =
          node.label !== undefined
            ? [{ kind: 'relabel', scope: graphAtPath(this.doc, path)!.scope, node: node.id, label: name }]
            : [{ kind: 'renameGroup', group: def.id, name }];
        this.dispatch(ops, 'Rename group');
      },
      // Tab in the name goes on into the group, as Tab on a selected group does
      () => this.enter([...path, node.id]),
    );
  }

  /**
   * What Tab does with the pointer at `screen`: enter the group there, else the one group
   * node selected (Ctrl+G selects the new group), else leave the group the view is in.
   */
  tabTarget(screen: Point): { readonly action: 'enter' | 'leave'; readonly path: ScopePath } | null {
    const hit = this.host.hitAtScreen(screen);
    const view = this.host.viewPath;
    const node =
      'node' in hit.hit
        ? graphAtPath(this.doc, hit.path)?.nodes.find((n) => n.id === (hit.hit as { node: string }).node)
        : undefined;
    const into =
      node?.type === GROUP_TYPE && this.host.scene.childFrame(hit.path, node.id) ? [...hit.path, node.id] : null;
    // a group the view is already in is left, not entered again
    if (into && !isPrefix(into, view)) return { action: 'enter', path: into };
    if (hit.path.length > view.length && isPrefix(view, hit.path)) return { action: 'enter', path: hit.path };
    const selected = this.selectedGroup();
    if (selected && !isPrefix(selected, view)) return { action: 'enter', path: selected };
    if (view.length > 0) return { action: 'leave', path: view.slice(0, -1) };
    return null;
  }

  /** The path into the group node that is the whole selection, when it has a frame to enter; else null. */
  private selectedGroup(): ScopePath | null {
    if (this.host.selection.size !== 1) return null;
    const [id] = this.host.selection;
    const path = this.host.selectionPath;
    const node = graphAtPath(this.doc, path)?.nodes.find((n) => n.id === id);
    return node?.type === GROUP_TYPE && this.host.scene.childFrame(path, id) ? [...path, id] : null;
  }

  /** Tab: into the group under the cursor or the selected group, else out of the group the view is in. */
  tab(screen: Point): void {
    const target = this.tabTarget(screen);
    if (!target) return this.host.notify('Tab enters a group: select a group node or point at one first', 'info');
    if (target.action === 'enter') this.enter(target.path);
    else this.goTo(target.path);
  }

  /** Double-click on a node of the graph at `path`: a group node zooms in (true); other nodes do nothing (false). */
  open(id: string, path: ScopePath): boolean {
    const node = graphAtPath(this.doc, path)?.nodes.find((n) => n.id === id);
    if (node?.type !== GROUP_TYPE || !this.host.scene.childFrame(path, id)) return false;
    this.enter([...path, id]);
    return true;
  }

  /** Zooms into the graph at `path` until its nodes fill the view. */
  enter(path: ScopePath): void {
    this.host.animateTo(this.host.scene.framing(path, this.host.camera, 48, 1.2), true, ENTER_MS);
  }

  /** Zooms out to the graph at `path` (an ancestor of the view's): the group the view was in, seen among its neighbours. */
  goTo(path: ScopePath): void {
    const view = this.host.viewPath;
    if (!isPrefix(path, view) || path.length === view.length) return this.enter(path);
    const child = view[path.length];
    const l: NodeLayout | undefined = this.host.scene.layouts(path).get(child);
    if (!l) return this.enter(path);
    const cam = this.host.camera;
    const zoom = clamp(Math.min(cam.width / (l.rect.w * 4), cam.height / (l.rect.h * 2)), 0.2, 1.2);
    this.host.animateTo({ ...cam, path, zoom, x: l.rect.x + l.rect.w / 2, y: l.rect.y + l.rect.h / 2 }, true, ENTER_MS);
  }

  // ---- interface edits (the inspector) -------------------------------------------------

  /** Renames a group definition. */
  rename(group: string, name: string): boolean {
    return this.dispatch([{ kind: 'renameGroup', group, name }], 'Rename group');
  }

  renamePort(group: string, side: 'input' | 'output', name: string, to: string): boolean {
    return this.dispatch([{ kind: 'renameInterfacePort', group, side, name, to }], 'Rename port');
  }

  movePort(group: string, side: 'input' | 'output', name: string, index: number): boolean {
    return this.dispatch([{ kind: 'moveInterfacePort', group, side, name, index }], 'Move port');
  }

  removePort(group: string, side: 'input' | 'output', name: string): boolean {
    return this.dispatch([{ kind: 'removeInterfacePort', group, side, name }], 'Remove port');
  }

  /** Adds a port (and the group/input or group/output node inside when the group has none). */
  addPort(group: string, side: 'input' | 'output', type: PortType): boolean {
    const def = Object.hasOwn(this.doc.groups, group) ? this.doc.groups[group] : undefined;
    if (!def) return false;
    const ports = side === 'input' ? def.inputs : def.outputs;
    let name = side === 'input' ? 'input' : 'output';
    for (let k = 2; ports.some((p) => p.name === name); k++) name = `${side}_${k}`;
    const port: InterfacePort = side === 'input' ? { name, type, default: zero(type) } : { name, type };
    const ops: Operation[] = [{ kind: 'addInterfacePort', group, side, port }];
    const ioType = side === 'input' ? GROUP_INPUT_TYPE : GROUP_OUTPUT_TYPE;
    if (!def.nodes.some((n) => n.type === ioType)) {
      const xs = def.nodes.map((n) => n.position[0]);
      const x = xs.length ? (side === 'input' ? Math.min(...xs) - 240 : Math.max(...xs) + 240) : 0;
      ops.unshift({
        kind: 'addNode',
        scope: { kind: 'group', id: group },
        node: {
          id: newId(
            def.nodes.map((n) => n.id),
            side,
          ),
          type: ioType,
          position: [x, def.nodes[0]?.position[1] ?? 0],
          params: {},
        },
      });
    }
    return this.dispatch(ops, 'Add port');
  }

  /** Promotes parameter `param` of inner node `node` (of the group at `path`) to a parameter of that group. */
  promote(path: ScopePath, node: string, param: string): boolean {
    const g = graphAtPath(this.doc, path);
    if (!g?.group) return false;
    const l = this.host.scene.layouts(path).get(node);
    const widget = l?.widgets.find((w) => w.param === param && w.target === 'param');
    const socket = l?.inputs.find((p) => p.name === param);
    if (!widget || !socket) {
      this.host.notify(
        `"${param}" cannot be promoted: it is set by its widget only and takes no wire, and a group parameter is fed through one`,
        'error',
      );
      return false;
    }
    const type = promotedType(widget.kind, widget.value, socket.type);
    if (!type) {
      this.host.notify(
        `"${param}" cannot be promoted: a group parameter is a number, vector, colour, integer or toggle that can also be wired`,
        'error',
      );
      return false;
    }
    const plan = promoteParamOps(this.doc, { group: g.group.id, node, param, type, value: widget.value });
    if ('error' in plan) {
      this.host.notify(plan.error, 'error');
      return false;
    }
    if (!this.dispatch(plan.ops, 'Promote parameter')) return false;
    this.host.notify(`"${param}" is now a parameter of ${g.group.name}: each group node sets its own value`, 'info');
    return true;
  }

  // ---- definitions that travel (paste, saved nodes) ------------------------------------

  /** The definitions pasted nodes need, as operations, and the clipboard with group ids as they end up. */
  pasteGroups(data: ClipboardData, target: Scope): { ops: Operation[]; data: ClipboardData } | string {
    if (!data.groups || Object.keys(data.groups).length === 0) {
      const missing = data.nodes.find(
        (n) => n.type === GROUP_TYPE && (n.group === undefined || !Object.hasOwn(this.doc.groups, n.group)),
      );
      return missing
        ? `cannot paste group node "${missing.id}": the clipboard does not hold its definition; copy it again`
        : { ops: [], data };
    }
    const inserted = insertGroups(this.doc, data.groups, target);
    if (typeof inserted === 'string') return inserted;
    return { ops: inserted.ops, data: { ...data, nodes: data.nodes.map((n) => renameGroupRef(n, inserted.ids)) } };
  }

  /** Operations adding a saved node's definitions for an instance in `target`, and the id of its definition in the document. */
  insertSaved(saved: SavedNode, target: Scope): { ops: Operation[]; group: string } | string {
    const mark = (def: GroupDefinition): GroupDefinition =>
      def.id === saved.root ? { ...def, origin: { id: saved.id, version: saved.version } } : def;
    const inserted = insertGroups(this.doc, saved.groups, target, mark);
    if (typeof inserted === 'string') return inserted;
    return { ops: inserted.ops, group: inserted.ids.get(saved.root) ?? saved.root };
  }

  /** Replaces definition `group` (every instance of it) by the saved version; instance values of ports that remain are kept. */
  updateFromSaved(group: string, saved: SavedNode): boolean {
    const current = Object.hasOwn(this.doc.groups, group) ? this.doc.groups[group] : undefined;
    if (!current) return false;
    const nested = Object.fromEntries(Object.entries(saved.groups).filter(([id]) => id !== saved.root));
    const inserted = insertGroups(this.doc, nested, { kind: 'group', id: group });
    if (typeof inserted === 'string') {
      this.host.notify(inserted, 'error');
      return false;
    }
    const def = saved.groups[saved.root];
    const next: GroupDefinition = {
      ...def,
      id: group,
      nodes: def.nodes.map((n) => renameGroupRef(n, inserted.ids)),
      origin: { id: saved.id, version: saved.version },
    };
    const ops: Operation[] = [...inserted.ops, { kind: 'replaceGroup', group: next }];
    // wires on ports the saved version no longer has would dangle: they go
    for (const scope of scopesUsing(this.doc, group)) {
      const g = scope.kind === 'root' ? this.doc : this.doc.groups[scope.id];
      const instances = new Set(g.nodes.filter((n) => n.type === GROUP_TYPE && n.group === group).map((n) => n.id));
      for (const e of g.edges) {
        const stale =
          (instances.has(e.to.node) && !next.inputs.some((p) => p.name === e.to.port)) ||
          (instances.has(e.from.node) && !next.outputs.some((p) => p.name === e.from.port));
        if (stale) ops.push({ kind: 'disconnect', scope, edge: e.id });
      }
    }
    return this.dispatch(ops, `Update ${saved.name}`);
  }
}

/** Scopes holding instances of `group`. */
function scopesUsing(doc: GraphDocument, group: string): Scope[] {
  const out: Scope[] = [];
  if (doc.nodes.some((n) => n.type === GROUP_TYPE && n.group === group)) out.push({ kind: 'root' });
  for (const id of Object.keys(doc.groups))
    if (doc.groups[id].nodes.some((n) => n.type === GROUP_TYPE && n.group === group)) out.push({ kind: 'group', id });
  return out;
}

/** The interface type a promoted parameter gets: its port type, or for a genType input the type of its value. */
function promotedType(kind: string, value: ParamValue, declared: string | undefined): PortType | null {
  if (kind === 'ramp' || kind === 'label') return null;
  if (declared !== undefined && isPortType(declared)) return declared;
  if (declared === 'genType' || declared === undefined) {
    if (typeof value === 'number') return 'float';
    if (typeof value === 'boolean') return 'bool';
    if (Array.isArray(value) && value.length >= 2 && value.length <= 4)
      return (['vec2', 'vec3', 'vec4'] as const)[value.length - 2];
  }
  return null;
}

function zero(type: PortType): ParamValue {
  return type === 'vec2'
    ? [0, 0]
    : type === 'vec3'
      ? [0, 0, 0]
      : type === 'vec4'
        ? [0, 0, 0, 1]
        : type === 'bool'
          ? false
          : 0;
}
