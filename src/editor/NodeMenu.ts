/**
 * The context menus (right-click). A node's: its preview mode (2D slice, sphere, plot, off),
 * edit as code, rename, frame, copy, duplicate, delete, and the group commands (group,
 * ungroup, enter or leave, save to My nodes), each greyed out where it does not apply. The
 * empty canvas's: add node, paste, select all, frame all. Styled like the menu bar's
 * dropdowns; closes on a choice, Escape or a press elsewhere.
 */
import type { NodeInstance } from '../graph/types';
import { commandById, keyLabel } from './commands/command';
import { EDITOR_COMMANDS } from './commands/editorCommands';

/** The preview modes a node can show, in menu order. */
export const PREVIEW_MODES: readonly { readonly mode: NonNullable<NodeInstance['preview']>; readonly label: string }[] =
  [
    { mode: 'slice', label: '2D slice' },
    { mode: 'raw', label: '2D slice, raw values' },
    { mode: 'sphere', label: 'Sphere' },
    { mode: 'plot', label: 'Plot (value along x)' },
    { mode: 'off', label: 'No preview' },
  ];

/** A menu entry that runs an editor command; greyed out when `run` is null (it does not apply here). */
export interface MenuCommand {
  /** data-command of the entry (tests and styling). */
  readonly id: string;
  readonly label: string;
  readonly shortcut: string;
  readonly run: (() => void) | null;
  /** Why it is greyed out, or what it does (the tooltip). */
  readonly title?: string;
}

/** What the menu's entries do. */
export interface NodeMenuActions {
  setPreview(mode: NonNullable<NodeInstance['preview']>): void;
  /** Absent when the node already is a code node (or has no library code). */
  convertToCode?: () => void;
  rename(): void;
  frame(): void;
  /** Copy, duplicate, delete: the registry's commands. */
  readonly edit: readonly MenuCommand[];
  /** The group commands, in menu order. */
  readonly group: readonly MenuCommand[];
}

export class NodeMenu {
  private element: HTMLDivElement | null = null;
  private readonly closeOnPress = (e: PointerEvent) => {
    if (this.element && !this.element.contains(e.target as Node)) this.close();
  };
  private readonly closeOnKey = (e: KeyboardEvent) => {
    if (e.key === 'Escape') this.close();
  };

  /** Whether the menu is showing. */
  get isOpen(): boolean {
    return this.element !== null;
  }

  /** Opens the menu for `node` at a page point. */
  show(node: NodeInstance, clientX: number, clientY: number, actions: NodeMenuActions): void {
    this.close();
    const list = document.createElement('div');
    list.className = 'tg-dropdown tg-node-menu';
    list.dataset.node = node.id;
    const current = node.preview ?? 'slice';
    const heading = document.createElement('div');
    heading.className = 'tg-dropdown-heading';
    heading.textContent = 'Preview';
    list.appendChild(heading);
    for (const { mode, label } of PREVIEW_MODES) {
      list.appendChild(
        this.item(`${mode === current ? '●' : '○'}  ${label}`, () => actions.setPreview(mode), { mode }),
      );
    }
    list.appendChild(Object.assign(document.createElement('div'), { className: 'tg-dropdown-sep' }));
    if (actions.convertToCode) list.appendChild(this.item('Edit as code', actions.convertToCode));
    list.appendChild(this.item('Rename', actions.rename, {}, keyLabel(commandById(EDITOR_COMMANDS, 'rename'))));
    list.appendChild(this.item('Frame', actions.frame, {}, keyLabel(commandById(EDITOR_COMMANDS, 'frame-selected'))));
    this.commands(list, actions.edit);
    this.commands(list, actions.group);
    this.open(list, clientX, clientY);
  }

  /** Opens the empty canvas's menu at a page point: `commands` in order. */
  showCanvas(clientX: number, clientY: number, commands: readonly MenuCommand[]): void {
    this.close();
    const list = document.createElement('div');
    list.className = 'tg-dropdown tg-node-menu tg-canvas-menu';
    for (const c of commands) list.appendChild(this.command(c));
    this.open(list, clientX, clientY);
  }

  /** A separator, then one entry per command. */
  private commands(list: HTMLElement, commands: readonly MenuCommand[]): void {
    if (commands.length === 0) return;
    list.appendChild(Object.assign(document.createElement('div'), { className: 'tg-dropdown-sep' }));
    for (const c of commands) list.appendChild(this.command(c));
  }

  private command(c: MenuCommand): HTMLButtonElement {
    const entry = this.item(c.label, c.run ?? (() => undefined), { command: c.id }, c.shortcut);
    entry.disabled = c.run === null;
    if (c.title) entry.title = c.title;
    return entry;
  }

  private open(list: HTMLDivElement, clientX: number, clientY: number): void {
    document.body.appendChild(list);
    // keep it inside the window
    const r = list.getBoundingClientRect();
    list.style.left = `${Math.max(4, Math.min(clientX, window.innerWidth - r.width - 4))}px`;
    list.style.top = `${Math.max(4, Math.min(clientY, window.innerHeight - r.height - 4))}px`;
    this.element = list;
    document.addEventListener('pointerdown', this.closeOnPress, true);
    document.addEventListener('keydown', this.closeOnKey, true);
  }

  close(): void {
    this.element?.remove();
    this.element = null;
    document.removeEventListener('pointerdown', this.closeOnPress, true);
    document.removeEventListener('keydown', this.closeOnKey, true);
  }

  private item(label: string, action: () => void, data: Record<string, string> = {}, shortcut = ''): HTMLButtonElement {
    const row = document.createElement('button');
    row.className = 'tg-dropdown-item';
    Object.assign(row.dataset, data);
    row.innerHTML = '<span class="label"></span><span class="shortcut"></span>';
    row.querySelector('.label')!.textContent = label;
    row.querySelector('.shortcut')!.textContent = shortcut;
    row.addEventListener('click', () => {
      this.close();
      action();
    });
    return row;
  }
}
