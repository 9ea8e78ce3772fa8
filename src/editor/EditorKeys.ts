/**
 * The graph editor's keyboard: a key typed in the editor runs its command from the registry
 * (commands/editorCommands.ts); space held pans, space tapped opens the palette. Several
 * editors on a page share the window's keys: one typed with nothing focused goes to the
 * editor pointed at last.
 */
import { commandForKey } from './commands/command';
import { EDITOR_COMMANDS, type Editor as CommandTarget } from './commands/editorCommands';

/** What the keys use of the graph editor (Editor implements it). */
export interface KeysHost extends CommandTarget {
  readonly element: HTMLElement;
  readonly tools: { spaceHeld: boolean };
  /** A DOM overlay that takes the keys itself is open (the palette, a widget's entry). */
  readonly overlayOpen: boolean;
  redraw(): void;
}

export class EditorKeys {
  /** The editor that gets keys typed with nothing focused: the last one pointed at. */
  private static lastUsed: EditorKeys | null = null;
  /** Whether the pointer went down while space was held: releasing space then ends a pan, it opens nothing. */
  private spaceUsed = false;
  private readonly onKeyDown = (e: KeyboardEvent) => this.keyDown(e);
  private readonly onKeyUp = (e: KeyboardEvent) => this.keyUp(e);
  private readonly markUsed = () => (EditorKeys.lastUsed = this);

  constructor(private readonly host: KeysHost) {
    EditorKeys.lastUsed ??= this;
    host.element.addEventListener('pointerdown', this.markUsed, true);
    window.addEventListener('keydown', this.onKeyDown);
    window.addEventListener('keyup', this.onKeyUp);
  }

  /** The pointer went down, or a tool used space-drag: releasing space does not open the palette. */
  notePan(): void {
    if (this.host.tools.spaceHeld) this.spaceUsed = true;
  }

  private keyDown(e: KeyboardEvent): void {
    if (isTyping(e.target) || this.host.overlayOpen) return;
    if (e.target instanceof Node && !this.host.element.contains(e.target) && e.target !== document.body) return;
    if (e.target === document.body && EditorKeys.lastUsed !== null && EditorKeys.lastUsed !== this) return;
    if (e.code === 'Space') {
      if (!this.host.tools.spaceHeld) {
        this.host.tools.spaceHeld = true;
        this.spaceUsed = false;
      }
      e.preventDefault();
      return;
    }
    const command = commandForKey(EDITOR_COMMANDS, 'editor', e);
    if (!command) return;
    command.run(this.host);
    e.preventDefault();
  }

  private keyUp(e: KeyboardEvent): void {
    if (e.code === 'Space' && this.host.tools.spaceHeld) {
      this.host.tools.spaceHeld = false;
      if (!this.spaceUsed && !isTyping(e.target)) this.host.openPalette();
      this.host.redraw();
    }
  }

  dispose(): void {
    window.removeEventListener('keydown', this.onKeyDown);
    window.removeEventListener('keyup', this.onKeyUp);
    this.host.element.removeEventListener('pointerdown', this.markUsed, true);
    if (EditorKeys.lastUsed === this) EditorKeys.lastUsed = null;
  }
}

function isTyping(target: EventTarget | null): boolean {
  if (!(target instanceof HTMLElement)) return false;
  return (
    target.isContentEditable ||
    target.tagName === 'INPUT' ||
    target.tagName === 'TEXTAREA' ||
    target.tagName === 'SELECT'
  );
}
