/**
 * The graph editor's commands, with their default keys (Blender's node editor where it
 * has the shortcut). EditorKeys.ts runs them from the keyboard; the app's menus, the context
 * menu, the help overlay and the embed API read them from here.
 */
import type { Point } from '../geometry';
import type { Command } from './command';

/** What the commands use of the graph editor (Editor implements it). */
export interface Editor {
  readonly store: { readonly canUndo: boolean; readonly canRedo: boolean };
  readonly active: string | null;
  readonly canvas: { readonly pointer: Point };
  readonly groups: {
    groupable(): { readonly ids: readonly string[] };
    ungroupable(): readonly string[];
    groupSelection(): void;
    ungroupSelection(): void;
    tab(screen: Point): void;
  };
  readonly clipboard: { duplicate(): void; copy(): Promise<void>; paste(): Promise<void> };
  /** Moves the selection with the pointer until a click, when the pointer is on the canvas. */
  grab(): void;
  readonly edits: { deleteSelection(): void };
  readonly view: { frameAll(): void; zoomBy(factor: number): void };
  undo(): void;
  redo(): void;
  openPalette(): void;
  renameNode(id: string): void;
  selectAll(): void;
  setSelection(ids: Iterable<string>): void;
  cancel(): void;
  frameSelection(): void;
}

const editor = (c: Omit<Command<Editor>, 'scope'>): Command<Editor> => ({ ...c, scope: 'editor' });

export const EDITOR_COMMANDS: readonly Command<Editor>[] = [
  editor({
    id: 'undo',
    label: 'Undo',
    keys: ['Ctrl+Z'],
    section: 'Add and edit',
    enabled: (e) => e.store.canUndo,
    run: (e) => e.undo(),
  }),
  editor({
    id: 'redo',
    label: 'Redo',
    keys: ['Ctrl+Shift+Z', 'Ctrl+Y'],
    section: 'Add and edit',
    enabled: (e) => e.store.canRedo,
    run: (e) => e.redo(),
  }),
  editor({
    id: 'add-node',
    label: 'Add node…',
    keys: ['Shift+A'],
    also: 'Space  ·  double-click',
    section: 'Add and edit',
    run: (e) => e.openPalette(),
  }),
  editor({
    id: 'duplicate',
    label: 'Duplicate',
    keys: ['Shift+D'],
    section: 'Add and edit',
    // Blender's Shift+D: the copy follows the pointer until a click places it
    run: (e) => {
      e.clipboard.duplicate();
      e.grab();
    },
  }),
  editor({
    id: 'grab',
    label: 'Move',
    keys: ['G'],
    section: 'Add and edit',
    run: (e) => e.grab(),
  }),
  editor({ id: 'copy', label: 'Copy', keys: ['Ctrl+C'], section: 'Add and edit', run: (e) => void e.clipboard.copy() }),
  editor({
    id: 'paste',
    label: 'Paste',
    keys: ['Ctrl+V'],
    section: 'Add and edit',
    run: (e) => void e.clipboard.paste(),
  }),
  editor({
    id: 'cut',
    label: 'Cut',
    keys: ['Ctrl+X'],
    section: 'Add and edit',
    run: (e) => void e.clipboard.copy().then(() => e.edits.deleteSelection()),
  }),
  editor({
    id: 'delete',
    label: 'Delete',
    keys: ['X', 'Delete', 'Backspace'],
    section: 'Add and edit',
    run: (e) => e.edits.deleteSelection(),
  }),
  editor({
    id: 'rename',
    label: 'Rename',
    keys: ['F2'],
    also: 'double-click a header',
    section: 'Add and edit',
    enabled: (e) => e.active !== null,
    run: (e) => e.active !== null && e.renameNode(e.active),
  }),
  editor({ id: 'select-all', label: 'Select all', keys: ['A'], section: 'Select', run: (e) => e.selectAll() }),
  editor({
    id: 'select-none',
    label: 'Select none',
    keys: ['Alt+A'],
    section: 'Select',
    run: (e) => e.setSelection([]),
  }),
  editor({
    id: 'cancel',
    label: 'Cancel the drag, or deselect',
    keys: ['Escape'],
    section: 'Select',
    run: (e) => e.cancel(),
  }),
  editor({ id: 'frame-all', label: 'Frame all', keys: ['Home'], section: 'View', run: (e) => e.view.frameAll() }),
  editor({
    id: 'frame-selected',
    label: 'Frame selected',
    keys: ['.', 'F'],
    section: 'View',
    run: (e) => e.frameSelection(),
  }),
  editor({
    id: 'zoom-in',
    label: 'Zoom in',
    keys: ['+', '='],
    also: 'wheel  ·  pinch',
    section: 'View',
    run: (e) => e.view.zoomBy(1.25),
  }),
  editor({ id: 'zoom-out', label: 'Zoom out', keys: ['-', '_'], section: 'View', run: (e) => e.view.zoomBy(0.8) }),
  editor({
    id: 'group',
    label: 'Group selection',
    keys: ['Ctrl+G'],
    section: 'Groups',
    enabled: (e) => e.groups.groupable().ids.length > 0,
    run: (e) => e.groups.groupSelection(),
  }),
  editor({
    id: 'ungroup',
    label: 'Ungroup',
    keys: ['Ctrl+Alt+G'],
    section: 'Groups',
    enabled: (e) => e.groups.ungroupable().length > 0,
    run: (e) => e.groups.ungroupSelection(),
  }),
  editor({
    id: 'enter-group',
    label: 'Enter the group under the cursor or selected, or leave the one in view',
    keys: ['Tab'],
    also: 'double-click a group',
    section: 'Groups',
    run: (e) => e.groups.tab(e.canvas.pointer),
  }),
];
