/**
 * The page's commands (files, meshes, export, help), with their default keys. App.ts runs them
 * from the keyboard and lists them in its menus; the help overlay lists them with the
 * graph editor's (editor/commands/editorCommands.ts).
 */
import type { Command } from '../editor/commands/command';

/** What the page's commands act on (App implements it). */
export interface AppCommandTarget {
  openFileDialog(): void;
  openMeshDialog(): void;
  saveFile(): void;
  exportPngDialog(): Promise<void>;
  exportTextureSetDialog(): Promise<void>;
  toggleHelp(): void;
  hideHelp(): void;
  readonly helpOpen: boolean;
}

const app = (c: Omit<Command<AppCommandTarget>, 'scope'>): Command<AppCommandTarget> => ({ ...c, scope: 'app' });

export const APP_COMMANDS: readonly Command<AppCommandTarget>[] = [
  app({ id: 'open', label: 'Open…', keys: ['Ctrl+O'], section: 'File', run: (a) => a.openFileDialog() }),
  app({
    id: 'open-mesh',
    label: 'Open mesh…',
    keys: ['Ctrl+Alt+O'],
    section: 'File',
    also: 'drop a .glb, .obj, or .gltf with its files on the window',
    run: (a) => a.openMeshDialog(),
  }),
  app({ id: 'save', label: 'Save', keys: ['Ctrl+S'], section: 'File', run: (a) => a.saveFile() }),
  app({
    id: 'export-png',
    label: 'Export PNG…',
    keys: ['Ctrl+Shift+E'],
    section: 'File',
    run: (a) => void a.exportPngDialog(),
  }),
  app({
    id: 'export-texture-set',
    label: 'Export texture set…',
    keys: ['Ctrl+Alt+E'],
    section: 'File',
    run: (a) => void a.exportTextureSetDialog(),
  }),
  app({ id: 'help', label: 'Keyboard shortcuts', keys: ['?'], section: 'File', run: (a) => a.toggleHelp() }),
  app({
    id: 'close-help',
    label: 'Close this help',
    keys: ['Escape'],
    section: 'File',
    enabled: (a) => a.helpOpen,
    run: (a) => a.hideHelp(),
  }),
];
