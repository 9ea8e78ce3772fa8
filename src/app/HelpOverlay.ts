/** The keyboard shortcut sheet (?): every command's keys from the registry, and the mouse gestures. */
import { keyLabel, type Command } from '../editor/commands/command';
import { EDITOR_COMMANDS } from '../editor/commands/editorCommands';
import { APP_COMMANDS } from './appCommands';

/** What the mouse does, by help section (the keys come from the commands). */
const GESTURES: Readonly<Record<string, readonly (readonly [string, string])[]>> = {
  'Add and edit': [
    ['Drag from a socket', 'Connect; drop in empty space to add a connected node'],
    ['Drag a connected input', 'Reconnect or disconnect the wire'],
  ],
  Select: [
    ['Click  ·  Shift click', 'Select / toggle'],
    ['Shift drag  ·  Ctrl drag', 'Box select (add / replace)'],
  ],
  View: [['Drag empty space  ·  Middle drag  ·  Space drag', 'Pan']],
  Groups: [
    ['Wheel on a group', 'Zoom into it: its nodes appear in its frame, editable there'],
    ['Breadcrumb (top left)', 'Where you are; click a level to zoom out to it'],
  ],
  Widgets: [
    ['Drag a slider', 'Change the value (Shift: fine, Ctrl: snap)'],
    ['Click a slider', 'Type a value (arithmetic allowed)'],
  ],
};

const SECTIONS = ['Add and edit', 'Select', 'View', 'Groups', 'Widgets', 'File'];

/** The help overlay's sections: each command's keys (and other ways to do it), then the gestures. */
export function shortcutSections(): {
  readonly group: string;
  readonly keys: readonly (readonly [string, string])[];
}[] {
  const commands: readonly Command<never>[] = [...EDITOR_COMMANDS, ...APP_COMMANDS] as readonly Command<never>[];
  return SECTIONS.map((group) => ({
    group,
    keys: [
      ...commands
        .filter((c) => c.section === group && c.id !== 'close-help')
        .map((c) => [[keyLabel(c, true), c.also].filter(Boolean).join('  ·  '), c.label] as const),
      ...(GESTURES[group] ?? []),
    ],
  }));
}

export class HelpOverlay {
  readonly element: HTMLDivElement;

  constructor(parent: HTMLElement) {
    this.element = document.createElement('div');
    this.element.className = 'tg-modal-backdrop tg-help';
    this.element.hidden = true;
    const box = document.createElement('div');
    box.className = 'tg-modal';
    box.innerHTML = `<h2>Keyboard shortcuts</h2><div class="tg-help-grid"></div><p class="tg-help-foot">Zooming is the way in: far away a node is a card with its preview; closer, its ports and widgets; closest, its GLSL, editable in place.</p>`;
    const grid = box.querySelector('.tg-help-grid')!;
    for (const g of shortcutSections()) {
      const sec = document.createElement('section');
      sec.innerHTML = `<h3></h3>`;
      sec.querySelector('h3')!.textContent = g.group;
      for (const [k, what] of g.keys) {
        const row = document.createElement('div');
        row.className = 'tg-help-row';
        row.innerHTML = `<kbd></kbd><span></span>`;
        row.querySelector('kbd')!.textContent = k;
        row.querySelector('span')!.textContent = what;
        sec.appendChild(row);
      }
      grid.appendChild(sec);
    }
    this.element.appendChild(box);
    this.element.addEventListener('pointerdown', (e) => {
      if (e.target === this.element) this.hide();
    });
    parent.appendChild(this.element);
  }

  toggle(): void {
    this.element.hidden = !this.element.hidden;
  }

  hide(): void {
    this.element.hidden = true;
  }
}
