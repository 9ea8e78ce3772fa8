/**
 * The context menus (right-click): a node's (what Editor.openNodeMenu shows, and which
 * group commands apply) and the empty canvas's, their entries the registry's commands.
 */
import type { NodeInstance } from '../graph/types';
import { codeConversionProblem } from './codeConversion';
import { commandById, keyLabel } from './commands/command';
import { EDITOR_COMMANDS, type Editor as CommandTarget } from './commands/editorCommands';
import type { Point } from './geometry';
import type { MenuCommand, NodeMenu } from './NodeMenu';
import type { GroupCommands } from './scopes/GroupCommands';
import type { SceneHit } from './scopes/hitScene';
import type { SavedNodesHost } from './scopes/savedNode';
import { samePath, type ScopePath } from './scopes/scopePath';
import type { Edge, GraphDocument } from '../graph/types';

/** What the context menu uses of the graph editor (Editor implements it). */
export interface NodeMenuHost {
  readonly doc: GraphDocument;
  readonly canvas: { readonly element: HTMLElement };
  readonly groups: GroupCommands;
  readonly savedNodes: SavedNodesHost | null;
  readonly selection: ReadonlySet<string>;
  readonly selectionPath: ScopePath;
  hitAtScreen(screen: Point): SceneHit;
  graphAt(path: ScopePath): { readonly nodes: readonly NodeInstance[]; readonly edges: readonly Edge[] };
  setSelection(ids: Iterable<string>, active?: string | null, path?: ScopePath): void;
  readonly edits: {
    setPreviewMode(node: string, preview: NodeInstance['preview'], path?: ScopePath): void;
    convertToCode(id: string, path?: ScopePath): void;
  };
  renameNode(id: string, path?: ScopePath): void;
  frameSelection(): void;
}

/** Opens `menu` for the node under a page point, at any depth, or the canvas's menu over empty canvas. */
export function openNodeMenu(
  editor: NodeMenuHost & CommandTarget,
  menu: NodeMenu,
  clientX: number,
  clientY: number,
): boolean {
  const r = editor.canvas.element.getBoundingClientRect();
  // the node under the pointer at any depth (inside groups too)
  const at = editor.hitAtScreen({ x: clientX - r.left, y: clientY - r.top });
  const path = at.path;
  const id = 'node' in at.hit ? at.hit.node : null;
  const node = id === null ? undefined : editor.graphAt(path).nodes.find((n) => n.id === id);
  if (!node) {
    menu.showCanvas(
      clientX,
      clientY,
      ['add-node', 'paste', 'select-all', 'frame-all'].map((id) => registryEntry(editor, id)),
    );
    return false;
  }
  // a node of the selection keeps the selection (to group it); another node becomes the selection
  if (editor.selection.has(node.id) && samePath(path, editor.selectionPath))
    editor.setSelection(editor.selection, node.id, path);
  else editor.setSelection([node.id], node.id, path);
  menu.show(node, clientX, clientY, {
    setPreview: (mode) => editor.edits.setPreviewMode(node.id, mode, path),
    ...(codeConversionProblem(node) === null ? { convertToCode: () => editor.edits.convertToCode(node.id, path) } : {}),
    rename: () => editor.renameNode(node.id, path),
    frame: () => editor.frameSelection(),
    edit: ['copy', 'duplicate', 'delete'].map((id) => registryEntry(editor, id)),
    group: groupMenuCommands(editor, node, { x: clientX - r.left, y: clientY - r.top }),
  });
  return true;
}

/** A menu entry that runs the registry's command `id`: its label and keys, greyed out where it does not apply. */
function registryEntry(editor: CommandTarget, id: string): MenuCommand {
  const command = commandById(EDITOR_COMMANDS, id);
  const enabled = command.enabled?.(editor) ?? true;
  return { id, label: command.label, shortcut: keyLabel(command), run: enabled ? () => command.run(editor) : null };
}

/** The context menu's group entries: the commands the keys run, each only where it applies. */
function groupMenuCommands(editor: NodeMenuHost, node: NodeInstance, screen: Point): MenuCommand[] {
  const g = editor.groups;
  const doc = editor.doc;
  const grouping = g.groupable().ids.length;
  const tab = g.tabTarget(screen);
  const def =
    node.type === 'group' && node.group !== undefined && Object.hasOwn(doc.groups, node.group)
      ? doc.groups[node.group]
      : undefined;
  const saved = editor.savedNodes;
  const keys = (id: string) => keyLabel(commandById(EDITOR_COMMANDS, id));
  return [
    {
      id: 'group',
      label: grouping > 1 ? `Group ${grouping} nodes` : 'Group selection',
      shortcut: keys('group'),
      run: grouping ? () => g.groupSelection() : null,
      title: grouping ? '' : 'The output and a group’s inputs and outputs cannot be grouped',
    },
    {
      id: 'ungroup',
      label: 'Ungroup',
      shortcut: keys('ungroup'),
      run: g.ungroupable().length ? () => g.ungroupSelection() : null,
      title: 'Put a group node’s nodes back in its place',
    },
    tab?.action === 'leave'
      ? { id: 'leave-group', label: 'Leave group', shortcut: keys('enter-group'), run: () => g.goTo(tab.path) }
      : {
          id: 'enter-group',
          label: 'Enter group',
          shortcut: keys('enter-group'),
          run: tab ? () => g.enter(tab.path) : null,
          title: tab ? 'Zoom into the group' : 'Not a group node',
        },
    {
      id: 'save-group',
      label: def && saved?.savedFor(def) ? 'Save group again to My nodes' : 'Save group to My nodes',
      shortcut: '',
      run: def && saved ? () => saved.save(def) : null,
      title: saved ? 'Keep this group as a reusable node in the palette’s My nodes' : 'My nodes are not available here',
    },
  ];
}
